// Checkpoints of a run (tdsim/README.md, *Checkpoints*): the whole state in binary, every double's
// exact bytes, so a resumed run ends bit-identical to an uninterrupted one. A checkpoint is tied to
// the executable and the inputs that wrote it (a fingerprint); it is not an exchange format.
// A state struct lists its fields once, for both directions:
//   template <class A, class S> static void fields(A& a, S& s) { a(s.x, s.y); }
// (S is the struct, const when writing).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <filesystem>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace tdsim {

namespace checkpoint_detail {
template <class T>
concept EigenPlain = requires(const T& v) {
  typename T::Scalar;
  T::RowsAtCompileTime;
  v.data();
  v.rows();
};
template <class T>
concept Listed = requires(T& s, int& a) {
  T::fields(a, s);
};
}  // namespace checkpoint_detail

class CheckpointWriter {
 public:
  template <class... T>
  void operator()(const T&... values) {
    (put(values), ...);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void raw(const void* data, std::size_t size) {
    if (size > 0) bytes_.append(static_cast<const char*>(data), size);  // an empty Eigen vector's data() is null
  }
  void count(std::size_t n) {
    const auto v = static_cast<std::uint64_t>(n);
    raw(&v, sizeof v);
  }
  template <class T>
  void put(const T& v) {
    if constexpr (checkpoint_detail::EigenPlain<T>) {
      count(static_cast<std::size_t>(v.rows()));
      count(static_cast<std::size_t>(v.cols()));
      raw(v.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(v.size()));
    } else if constexpr (checkpoint_detail::Listed<T>) {
      T::fields(*this, v);
    } else if constexpr (std::is_trivially_copyable_v<T>) {
      raw(&v, sizeof v);
    } else {
      put_container(v);
    }
  }
  template <class T>
  void put_container(const std::vector<T>& v) {
    count(v.size());
    for (const auto& e : v) put(e);
  }
  template <class T>
  void put_container(const std::deque<T>& v) {
    count(v.size());
    for (const auto& e : v) put(e);
  }
  template <class T, std::size_t N>
  void put_container(const std::array<T, N>& v) {
    for (const auto& e : v) put(e);
  }
  template <class T, class U>
  void put_container(const std::pair<T, U>& v) {
    put(v.first);
    put(v.second);
  }
  void put_container(const std::string& v) {
    count(v.size());
    raw(v.data(), v.size());
  }

  std::string bytes_;
};

/// Reads what a CheckpointWriter wrote, in the same order; a checkpoint that ends early or holds an
/// impossible size is an Error naming `source`.
class CheckpointReader {
 public:
  CheckpointReader(std::string bytes, std::string source) : bytes_(std::move(bytes)), source_(std::move(source)) {}
  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }
  bool at_end() const { return offset_ == bytes_.size(); }
  const std::string& source() const { return source_; }
  /// The Error for a checkpoint that does not hold what this build writes.
  [[noreturn]] void corrupt() const;

 private:
  void raw(void* data, std::size_t size) {
    if (size == 0) return;  // an empty Eigen vector's data() is null, which memcpy may not take
    if (size > bytes_.size() - offset_) corrupt();
    std::memcpy(data, bytes_.data() + offset_, size);
    offset_ += size;
  }
  /// A count of elements of at least `element_bytes` each, no more than the bytes left can hold.
  std::size_t count(std::size_t element_bytes) {
    std::uint64_t n = 0;
    raw(&n, sizeof n);
    if (element_bytes > 0 && n > (bytes_.size() - offset_) / element_bytes) corrupt();
    return static_cast<std::size_t>(n);
  }
  template <class T>
  void get(T& v) {
    if constexpr (checkpoint_detail::EigenPlain<T>) {
      const auto rows = count(0), cols = count(0);
      if ((T::RowsAtCompileTime != Eigen::Dynamic && rows != std::size_t(T::RowsAtCompileTime)) ||
          (T::ColsAtCompileTime != Eigen::Dynamic && cols != std::size_t(T::ColsAtCompileTime)) ||
          (cols > 0 && rows > (bytes_.size() - offset_) / sizeof(typename T::Scalar) / cols))
        corrupt();
      v.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
      raw(v.data(), sizeof(typename T::Scalar) * rows * cols);
    } else if constexpr (checkpoint_detail::Listed<T>) {
      T::fields(*this, v);
    } else if constexpr (std::is_trivially_copyable_v<T>) {
      raw(&v, sizeof v);
    } else {
      get_container(v);
    }
  }
  template <class T>
  void get_container(std::vector<T>& v) {
    v.resize(count(1));
    for (auto& e : v) get(e);
  }
  template <class T>
  void get_container(std::deque<T>& v) {
    v.resize(count(1));
    for (auto& e : v) get(e);
  }
  template <class T, std::size_t N>
  void get_container(std::array<T, N>& v) {
    for (auto& e : v) get(e);
  }
  template <class T, class U>
  void get_container(std::pair<T, U>& v) {
    get(v.first);
    get(v.second);
  }
  void get_container(std::string& v) {
    v.resize(count(1));
    raw(v.data(), v.size());
  }

  std::string bytes_;
  std::string source_;
  std::size_t offset_ = 0;
};

/// `bytes` into `path` through a temporary sibling renamed into place (IoError when it cannot).
void write_checkpoint_file(const std::filesystem::path& path, const std::string& bytes);
/// The checkpoint at `path` (IoError when it cannot be read).
CheckpointReader read_checkpoint_file(const std::filesystem::path& path);

}  // namespace tdsim
