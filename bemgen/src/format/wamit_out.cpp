// WAMIT's .out reader: the header lines of bemgen/format/wamit_out.hpp, matched by their labels (as WEC-Sim's
// readWAMIT.m and bemio's wamit.py do), and the first added-mass table for the highest mode index.
// SI units as printed (ULEN = 1 in every public run: m, m/s², m³, kg/m³).
#include "bemgen/format/wamit_out.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

#include "meshes/error.hpp"
#include "meshes/files.hpp"

namespace bemgen::format {

namespace {

/// The line being read, for "file:line: expected ..." messages.
struct Where {
  const std::filesystem::path& path;
  int line = 0;
  const std::string* text = nullptr;

  [[noreturn]] void fail(const std::string& expected) const {
    std::string_view shown(*text);
    const auto first = shown.find_first_not_of(' ');
    shown = first == std::string_view::npos ? std::string_view{} : shown.substr(first);
    throw meshes::InputError(fmt::format("{}:{}: expected {}, got '{}'", path.string(), line, expected, shown));
  }
};

bool blank(char c) { return c == ' ' || c == '\t'; }

/// The position just after `label` in the line, when the line has it.
std::optional<std::size_t> after(const std::string& text, std::string_view label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return std::nullopt;
  return at + label.size();
}

/// The number at `pos` (after blanks); moves `pos` past it. It must parse, be finite, and end at a
/// blank, the line's end or a sign: WAMIT's fixed-width fields run together when a value fills its
/// field, and the sign then starts the next one.
double number_at(const Where& at, std::size_t& pos, const std::string& expected) {
  const std::string& text = *at.text;
  while (pos < text.size() && blank(text[pos])) ++pos;
  // strtod would also read "inf", "nan" and hex floats, none of which WAMIT writes.
  if (pos >= text.size() || !(std::isdigit(static_cast<unsigned char>(text[pos])) || text[pos] == '-' ||
                              text[pos] == '+' || text[pos] == '.')) {
    at.fail(expected);
  }
  const char* start = text.c_str() + pos;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(start, &end);
  if (end == start || errno == ERANGE || !std::isfinite(value)) at.fail(expected);
  pos += static_cast<std::size_t>(end - start);
  if (pos < text.size() && !blank(text[pos]) && text[pos] != '-' && text[pos] != '+') at.fail(expected);
  return value;
}

double positive_at(const Where& at, std::size_t& pos, const std::string& expected) {
  const double value = number_at(at, pos, expected);
  if (!(value > 0.0)) at.fail(expected);
  return value;
}

/// `count` numbers from `pos` to the end of the line, nothing after them.
Eigen::VectorXd numbers_to_end(const Where& at, std::size_t pos, int count, const std::string& expected) {
  Eigen::VectorXd values(count);
  for (int k = 0; k < count; ++k) values(k) = number_at(at, pos, expected);
  if (at.text->find_first_not_of(" \t", pos) != std::string::npos) at.fail(expected);
  return values;
}

/// A header value that WAMIT prints once: a second one means two runs in one file, or a broken one.
void set_once(std::optional<double>& field, int& line_of, double value, const Where& at, const char* label) {
  if (field) at.fail(fmt::format("one '{}' line (the first is line {})", label, line_of));
  field = value;
  line_of = at.line;
}

/// The positive integer at `pos` (after blanks), e.g. a body number or a mode index.
int index_at(const Where& at, std::size_t& pos, const std::string& expected) {
  const std::string& text = *at.text;
  while (pos < text.size() && blank(text[pos])) ++pos;
  if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos]))) at.fail(expected);
  const char* start = text.c_str() + pos;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(start, &end, 10);
  if (errno == ERANGE || value < 1 || value > 1'000'000) at.fail(expected);
  pos += static_cast<std::size_t>(end - start);
  if (pos < text.size() && !blank(text[pos])) at.fail(expected);
  return static_cast<int>(value);
}

void read_origin(const Where& at, std::size_t pos, WamitOutBody& body) {
  const std::string expected = "'XBODY = x YBODY = y ZBODY = z PHIBODY = degrees'";
  body.origin.x() = number_at(at, pos, expected);
  for (auto [label, field] : {std::pair{"YBODY =", &body.origin.y()}, std::pair{"ZBODY =", &body.origin.z()},
                              std::pair{"PHIBODY =", &body.heading_deg}}) {
    const auto next = at.text->find(label, pos);
    if (next == std::string::npos) at.fail(expected);
    pos = next + std::string_view(label).size();
    *field = number_at(at, pos, expected);
  }
  if (at.text->find_first_not_of(" \t", pos) != std::string::npos) at.fail(expected);
}

/// One header line: the labels of tdsim/wamit_out.hpp, each wherever it sits in the line (gravity and
/// ULEN share one, and so do depth and density from v7.2).
void read_header_line(const Where& at, WamitOut& out) {
  const std::string& text = *at.text;
  if (auto pos = after(text, "Gravity:")) {
    const double g = positive_at(at, *pos, "a gravity > 0 (m/s²) after 'Gravity:'");
    set_once(out.gravity, out.line_of_gravity, g, at, "Gravity:");
  }
  if (auto pos = after(text, "Length scale:")) {
    const double ulen = positive_at(at, *pos, "a length scale ULEN > 0 (m) after 'Length scale:'");
    set_once(out.ulen, out.line_of_ulen, ulen, at, "Length scale:");
  }
  if (auto pos = after(text, "Water depth:")) {
    const std::string expected = "a depth > 0 (m) or 'infinite' after 'Water depth:'";
    const auto word = text.find_first_not_of(" \t", *pos);
    double depth = std::numeric_limits<double>::infinity();
    if (word != std::string::npos && text.compare(word, 8, "infinite") == 0) {
      *pos = word + 8;
      if (*pos < text.size() && !blank(text[*pos])) at.fail(expected);
    } else {
      depth = positive_at(at, *pos, expected);
    }
    set_once(out.depth, out.line_of_depth, depth, at, "Water depth:");
  }
  if (auto pos = after(text, "Water density:")) {
    const double rho = positive_at(at, *pos, "a density > 0 (kg/m³) after 'Water density:'");
    set_once(out.density, out.line_of_density, rho, at, "Water density:");
  }
  if (auto pos = after(text, "Body number:")) {
    // Multi-body runs number their bodies 1..NBODY, each followed by its XBODY line.
    const auto expected =
        fmt::format("'Body number: N= {}' (bodies in order, each with its XBODY line)", out.bodies.size() + 1);
    const auto n = text.find("N=", *pos);
    if (n == std::string::npos) at.fail(expected);
    std::size_t p = n + 2;
    if (index_at(at, p, expected) != static_cast<int>(out.bodies.size()) + 1) at.fail(expected);
  }
  if (auto pos = after(text, "XBODY =")) {
    WamitOutBody body;
    body.line = at.line;
    read_origin(at, *pos, body);
    out.bodies.push_back(body);
  }
  if (auto pos = after(text, "Volumes (VOLX,VOLY,VOLZ):")) {
    const std::string expected = "three volumes VOLX VOLY VOLZ (m³) after an 'XBODY =' line";
    if (out.bodies.empty() || out.bodies.back().volume) at.fail(expected);
    out.bodies.back().volume = numbers_to_end(at, *pos, 3, expected).mean();
  }
  if (auto pos = after(text, "Center of Buoyancy (Xb,Yb,Zb):")) {
    const std::string expected = "three coordinates Xb Yb Zb (m) after an 'XBODY =' line";
    if (out.bodies.empty() || out.bodies.back().cob) at.fail(expected);
    out.bodies.back().cob = Eigen::Vector3d(numbers_to_end(at, *pos, 3, expected));
  }
}

}  // namespace

WamitOut read_wamit_out(const std::filesystem::path& path) {
  if (!meshes::path_exists(path)) {
    throw meshes::IoError(fmt::format("the WAMIT .out file '{}' does not exist", path.string()));
  }
  std::ifstream in(path);
  if (!in) throw meshes::IoError(fmt::format("cannot open the WAMIT .out file '{}'", path.string()));

  WamitOut out;
  out.path = path;
  // The header ends where FORCE's output starts; after it only the first added-mass table is read.
  enum class Part { header, before_table, table_head, table_rows } part = Part::header;
  std::string text;
  Where at{path, 0, &text};
  bool table_read = false;
  while (!table_read && std::getline(in, text)) {
    ++at.line;
    if (!text.empty() && text.back() == '\r') text.pop_back();  // .out files made on Windows
    const auto first = text.find_first_not_of(" \t");
    switch (part) {
      case Part::header:
        if (text.find("Output from") != std::string::npos && text.find("WAMIT") != std::string::npos) {
          part = Part::before_table;
        } else {
          read_header_line(at, out);
        }
        break;
      case Part::before_table:
        if (text.find("ADDED-MASS") != std::string::npos) part = Part::table_head;
        break;
      case Part::table_head:  // blank lines and the column titles "I  J  A(I,J) [B(I,J)]"
        if (first == std::string::npos || text.find("A(I,J)") != std::string::npos) break;
        part = Part::table_rows;
        [[fallthrough]];
      case Part::table_rows: {
        // The rows end at a blank line (or, defensively, at a line that is not a row).
        if (first == std::string::npos || !std::isdigit(static_cast<unsigned char>(text[first]))) {
          table_read = true;
          break;
        }
        const std::string expected = "a row 'I J A(I,J)' of the added-mass table";
        std::size_t pos = 0;
        const int i = index_at(at, pos, expected);
        const int j = index_at(at, pos, expected);
        number_at(at, pos, expected);
        out.highest_mode_index = std::max({out.highest_mode_index, i, j});
        break;
      }
    }
  }
  // A one-body run's generalized modes follow its six rigid ones; with several bodies the .out does
  // not say whose they are (that is in the .cfg's NEWMDS(k)).
  if (out.bodies.size() == 1) out.bodies.front().modes = std::max(6, out.highest_mode_index);
  return out;
}

Eigen::Vector3d body_to_global(const WamitOutBody& body, const Eigen::Vector3d& point) {
  const double phi = body.heading_deg * std::numbers::pi / 180.0;
  return body.origin + Eigen::Vector3d(std::cos(phi) * point.x() - std::sin(phi) * point.y(),
                                       std::sin(phi) * point.x() + std::cos(phi) * point.y(), point.z());
}

}  // namespace bemgen::format
