// AeroDyn v15 blade and AirfoilInfo polar files. Both are read as their meaningful lines (blank lines
// and lines starting with '!' dropped), each key line being "value Key [comment]" as AeroDyn's own
// parser expects; the keys are checked in the order AeroDyn reads them.
#include "tdsim/aero/aerodyn_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "meshes/error.hpp"

namespace tdsim::aero {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

struct Line {
  int number = 0;
  std::vector<std::string> tokens;
};

bool equal_nocase(const std::string& a, const std::string& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](char x, char y) { return std::tolower(x) == std::tolower(y); });
}

std::optional<double> parse_number(const std::string& token) {
  double value = 0.0;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc{} || end != last) return std::nullopt;
  return value;
}

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw meshes::IoError(fmt::format("{}: cannot read the AeroDyn file", path.string()));
    std::string text;
    int number = 0;
    while (std::getline(in, text)) {
      ++number;
      std::istringstream words(text);
      Line line{.number = number, .tokens = {}};
      for (std::string w; words >> w;) {
        if (w.front() == '!') break;
        line.tokens.push_back(w);
      }
      if (!line.tokens.empty()) lines_.push_back(std::move(line));
    }
    last_line_ = number;
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw meshes::InputError(fmt::format("{}:{}: {}", path_.string(), line, what));
  }

  bool done() const { return next_ >= lines_.size(); }
  const Line& peek() const {
    if (done()) fail(last_line_, "the file ends early");
    return lines_[next_];
  }
  const Line& take() {
    const Line& line = peek();
    ++next_;
    return line;
  }
  bool next_is_key(const std::string& key) const {
    return !done() && peek().tokens.size() >= 2 && equal_nocase(peek().tokens[1], key);
  }

  /// The value token of the line "value key …", which must come next.
  const std::string& key_value(const std::string& key) {
    if (done()) fail(last_line_, fmt::format("expected the key {} before the end of the file", key));
    const Line& line = peek();
    if (line.tokens.size() < 2 || !equal_nocase(line.tokens[1], key)) {
      fail(line.number, fmt::format("expected the key {} (\"value {}\"), found \"{}\"", key, key, line.tokens[0]));
    }
    ++next_;
    return line.tokens[0];
  }
  double key_number(const std::string& key) {
    const int line = peek().number;
    const std::string& value = key_value(key);
    const auto number = parse_number(value);
    if (!number) fail(line, fmt::format("expected a number for {}, found \"{}\"", key, value));
    return *number;
  }
  int key_count(const std::string& key, int minimum) {
    const int line = peek().number;
    const double value = key_number(key);
    constexpr double most = 1e6;  // rows of a table or nodes of a blade: more is no AeroDyn file
    if (value != std::floor(value) || value < minimum || value > most) {
      fail(line, fmt::format("expected an integer from {} to {:.0f} for {}, found {}", minimum, most, key, value));
    }
    return static_cast<int>(value);
  }
  bool key_flag(const std::string& key) {
    const int line = peek().number;
    const std::string& value = key_value(key);
    if (equal_nocase(value, "true") || value == "T") return true;
    if (equal_nocase(value, "false") || value == "F") return false;
    fail(line, fmt::format("expected True or False for {}, found \"{}\"", key, value));
  }

  /// The next line as a row of numbers (all tokens numeric), or nullopt when it is not one.
  std::optional<std::vector<double>> numeric_row() const {
    if (done()) return std::nullopt;
    std::vector<double> row;
    for (const std::string& t : peek().tokens) {
      const auto v = parse_number(t);
      if (!v) return std::nullopt;
      row.push_back(*v);
    }
    return row;
  }
  void skip() { ++next_; }
  int last_line() const { return last_line_; }

 private:
  std::filesystem::path path_;
  std::vector<Line> lines_;
  std::size_t next_ = 0;
  int last_line_ = 0;
};

PolarTable read_table(Reader& in) {
  PolarTable table;
  const int re_line = in.peek().number;
  table.reynolds = in.key_number("Re") * 1e6;
  if (!(table.reynolds > 0.0)) in.fail(re_line, "expected a Reynolds number > 0 (in millions) for Re");
  table.user_property = in.key_number("UserProp");
  // The unsteady-aerodynamics parameters (alpha0 … filtCutOff, their number depends on the
  // AirfoilInfo version) are not used by the quasi-steady BEM: skipped up to NumAlf.
  if (in.key_flag("InclUAdata")) {
    while (!in.next_is_key("NumAlf")) {
      if (in.done() || in.peek().tokens.size() < 2 || in.numeric_row()) {
        in.fail(in.done() ? in.last_line() : in.peek().number,
                "expected the unsteady-aerodynamics parameters (\"value key\" lines) and then NumAlf");
      }
      in.skip();
    }
  }
  const int num_alf_line = in.peek().number;
  const int rows = in.key_count("NumAlf", 2);
  std::size_t columns = 0;
  for (int r = 0; r < rows; ++r) {
    const auto row = in.numeric_row();
    if (!row) {
      in.fail(in.done() ? in.last_line() : in.peek().number,
              fmt::format("NumAlf (line {}) says {} rows of alpha Cl Cd [Cm], found {}", num_alf_line, rows, r));
    }
    const int line = in.peek().number;
    if (r == 0) columns = std::min<std::size_t>(row->size(), 4);
    if (row->size() < 3 || row->size() < columns) {
      in.fail(line, fmt::format("expected {} columns (alpha Cl Cd{}), found {}", std::max<std::size_t>(columns, 3),
                                columns >= 4 ? " Cm" : "", row->size()));
    }
    const double alpha = (*row)[0] * deg;
    if (!table.alpha.empty() && !(alpha > table.alpha.back())) {
      in.fail(line,
              fmt::format("expected alpha increasing, found {} deg after {} deg", (*row)[0], table.alpha.back() / deg));
    }
    table.alpha.push_back(alpha);
    table.cl.push_back((*row)[1]);
    table.cd.push_back((*row)[2]);
    table.cm.push_back(columns >= 4 ? (*row)[3] : 0.0);
    in.skip();
  }
  if (in.numeric_row()) {
    in.fail(in.peek().number, fmt::format("NumAlf (line {}) says {} rows, but more rows follow", num_alf_line, rows));
  }
  table.has_cm = columns >= 4;
  return table;
}

}  // namespace

std::vector<AeroDynBladeNode> read_aerodyn_blade(const std::filesystem::path& path,
                                                 std::optional<double> blade_length) {
  Reader in(path);
  // Title lines and section rulers come before NumBlNds.
  while (!in.done() && !in.next_is_key("NumBlNds")) in.skip();
  if (in.done()) in.fail(in.last_line(), "expected the key NumBlNds (\"value NumBlNds\")");
  const int count = in.key_count("NumBlNds", 2);
  in.take();  // column names
  in.take();  // units
  std::vector<AeroDynBladeNode> nodes;
  for (int k = 0; k < count; ++k) {
    const auto row = in.numeric_row();
    const int line = in.done() ? in.last_line() : in.peek().number;
    if (!row) in.fail(line, fmt::format("NumBlNds says {} nodes, found {} rows of numbers", count, k));
    if (row->size() < 7) {
      in.fail(line, fmt::format("expected 7 columns (BlSpn BlCrvAC BlSwpAC BlCrvAng BlTwist BlChord BlAFID), found {}",
                                row->size()));
    }
    const auto& v = *row;
    if (v[6] != std::floor(v[6]) || v[6] < 1)
      in.fail(line, fmt::format("expected BlAFID >= 1 (an integer), found {}", v[6]));
    if (!(v[5] > 0.0)) in.fail(line, fmt::format("expected BlChord > 0, found {}", v[5]));
    if (!nodes.empty() && !(v[0] > nodes.back().span)) {
      in.fail(line, fmt::format("expected BlSpn increasing, found {} m after {} m", v[0], nodes.back().span));
    }
    if (v[0] < 0.0) in.fail(line, fmt::format("expected BlSpn >= 0, found {} m", v[0]));
    if (blade_length && v[0] > *blade_length * (1.0 + 1e-9)) {
      in.fail(line,
              fmt::format("BlSpn {} m is beyond the tip (blade length TipRad - HubRad = {} m)", v[0], *blade_length));
    }
    if (!(v[6] >= 1.0 && v[6] <= 1e6 && v[6] == std::floor(v[6]))) {
      in.fail(line, fmt::format("expected BlAFID a positive integer (an airfoil's number), found {}", v[6]));
    }
    nodes.push_back({.span = v[0],
                     .curve_offset = v[1],
                     .sweep_offset = v[2],
                     .curve_angle = v[3] * deg,
                     .twist = v[4] * deg,
                     .chord = v[5],
                     .airfoil_id = static_cast<int>(v[6])});
    in.skip();
  }
  return nodes;
}

Airfoil read_aerodyn_airfoil(const std::filesystem::path& path) {
  Reader in(path);
  Airfoil airfoil;
  airfoil.name = path.stem().string();
  const int order_line = in.peek().number;
  const std::string order = in.key_value("InterpOrd");
  if (!equal_nocase(order, "\"default\"") && !equal_nocase(order, "default") && order != "1") {
    in.fail(order_line, fmt::format("expected InterpOrd 1 or \"DEFAULT\" (linear), found {}", order));
  }
  in.key_number("NonDimArea");
  in.key_value("NumCoords");                 // a count or @"coordinates file": the shape is not needed
  if (in.next_is_key("BL_file")) in.skip();  // AirfoilInfo v1.01 (aeroacoustics only)
  const int tables = in.key_count("NumTabs", 1);
  for (int t = 0; t < tables; ++t) {
    const int line = in.done() ? in.last_line() : in.peek().number;
    airfoil.tables.push_back(read_table(in));
    if (t > 0 && !(airfoil.tables[t].reynolds > airfoil.tables[t - 1].reynolds)) {
      in.fail(line, "expected the tables' Re increasing");
    }
  }
  return airfoil;
}

}  // namespace tdsim::aero
