// Round-robin assignment of problems to ranks and the byte form of their results (distribute.hpp).
#include "bemgen/distribute.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace bemgen {

std::vector<std::size_t> problems_of_rank(std::size_t problems, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks) throw std::invalid_argument("problems_of_rank: no such rank");
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(rank); k < problems; k += static_cast<std::size_t>(ranks))
    mine.push_back(k);
  return mine;
}

namespace {

class ByteWriter {
 public:
  template <typename T>
  void scalar(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <typename Matrix>
  void matrix(const Matrix& m) {
    scalar<std::int64_t>(m.rows());
    scalar<std::int64_t>(m.cols());
    const auto* p = reinterpret_cast<const char*>(m.data());
    bytes_.insert(bytes_.end(), p, p + sizeof(typename Matrix::Scalar) * m.size());
  }
  void text(const std::string& s) {
    scalar<std::int64_t>(static_cast<std::int64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void numbers(const std::vector<double>& v) {
    scalar<std::int64_t>(static_cast<std::int64_t>(v.size()));
    for (double x : v) scalar(x);
  }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  std::vector<char> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<char>& bytes) : bytes_(bytes) {}
  bool done() const { return at_ == bytes_.size(); }
  template <typename T>
  T scalar() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <typename Matrix>
  Matrix matrix() {
    const auto rows = count(), cols = count();
    Matrix m(rows, cols);
    const std::size_t bytes = sizeof(typename Matrix::Scalar) * rows * cols;
    const char* source = take(bytes);
    if (bytes > 0) std::memcpy(m.data(), source, bytes);  // an empty matrix has no data pointer
    return m;
  }
  std::string text() {
    const auto n = count();
    const char* p = take(n);
    return std::string(p, p + n);
  }
  std::vector<double> numbers() {
    std::vector<double> v(count());
    for (double& x : v) x = scalar<double>();
    return v;
  }

 private:
  std::size_t count() {
    const auto n = scalar<std::int64_t>();
    if (n < 0 || std::size_t(n) > bytes_.size()) throw std::runtime_error("unpack: corrupt size field");
    return std::size_t(n);
  }
  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("unpack: the bytes end early");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<char> pack(const std::vector<Outcome>& outcomes) {
  ByteWriter out;
  for (const auto& o : outcomes) {
    const auto& r = o.result;
    out.scalar<std::uint64_t>(o.index);
    out.text(o.error);
    out.scalar<std::int32_t>(static_cast<std::int32_t>(r.problem.kind));
    out.scalar(r.problem.omega);
    out.numbers(r.problem.headings_rad);
    out.matrix(r.added_mass);
    out.matrix(r.damping);
    out.matrix(r.excitation);
    out.matrix(r.froude_krylov);
    out.matrix(r.scattering);
    out.matrix(r.haskind);
    out.scalar(r.assembly_seconds);
    out.scalar(r.solve_seconds);
    out.scalar(r.reciprocal_condition);
  }
  return out.take();
}

std::vector<Outcome> unpack(const std::vector<char>& bytes) {
  ByteReader in(bytes);
  std::vector<Outcome> outcomes;
  while (!in.done()) {
    Outcome o;
    auto& r = o.result;
    o.index = in.scalar<std::uint64_t>();
    o.error = in.text();
    r.problem.kind = static_cast<Problem::Kind>(in.scalar<std::int32_t>());
    r.problem.omega = in.scalar<double>();
    r.problem.headings_rad = in.numbers();
    r.added_mass = in.matrix<Eigen::MatrixXd>();
    r.damping = in.matrix<Eigen::MatrixXd>();
    r.excitation = in.matrix<Eigen::MatrixXcd>();
    r.froude_krylov = in.matrix<Eigen::MatrixXcd>();
    r.scattering = in.matrix<Eigen::MatrixXcd>();
    r.haskind = in.matrix<Eigen::MatrixXcd>();
    r.assembly_seconds = in.scalar<double>();
    r.solve_seconds = in.scalar<double>();
    r.reciprocal_condition = in.scalar<double>();
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

}  // namespace bemgen
