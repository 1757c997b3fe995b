// MAP++ and MoorDyn (v1, v2) input files into a MooringSystem (tdsim/src/mooring/README.md §4). The
// file is cut into sections at its dashed lines, each named by the first key phrase the line holds.
// A table's leading rows whose key column is not a number are its column names, its units and
// MoorDyn-F's count lines; every row after them is data. SI units: m, kg, N, s; angles in degrees.
#include "tdsim/mooring/mooring_file.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

enum class SectionKind { LineTypes, Points, Lines, Options, Ignored, Refused };
enum class Format { Map, MoorDyn1, MoorDyn2 };

struct Phrase {
  const char* text;
  SectionKind kind;
};

// Looked for in this order inside the upper-cased dashed line; a dashed line holding none (MoorDyn's
// title line, its closing line) starts a part whose rows are not read.
constexpr Phrase section_phrases[] = {
    {"LINE DICTIONARY", SectionKind::LineTypes},
    {"LINE TYPES", SectionKind::LineTypes},
    {"ROD TYPES", SectionKind::Refused},
    {"ROD DICTIONARY", SectionKind::Refused},
    {"ROD PROPERTIES", SectionKind::Refused},
    {"ROD LIST", SectionKind::Refused},
    {"RODS", SectionKind::Refused},
    {"BODIES", SectionKind::Refused},
    {"BODY LIST", SectionKind::Refused},
    {"BODY PROPERTIES", SectionKind::Refused},
    {"FAILURE", SectionKind::Refused},
    {"EXTERNAL LOADS", SectionKind::Refused},
    {"CONTROL", SectionKind::Refused},
    {"NODE PROPERTIES", SectionKind::Points},
    {"CONNECTION PROPERTIES", SectionKind::Points},
    {"POINT PROPERTIES", SectionKind::Points},
    {"POINT LIST", SectionKind::Points},
    {"POINTS", SectionKind::Points},
    {"LINE PROPERTIES", SectionKind::Lines},
    {"LINE LIST", SectionKind::Lines},
    {"LINES", SectionKind::Lines},
    {"OPTIONS", SectionKind::Options},
    {"OUTPUT", SectionKind::Ignored},
};

struct Row {
  int line = 0;  ///< 1-based, in the file
  std::string text;
};

struct Section {
  SectionKind kind = SectionKind::Ignored;
  std::string heading;  ///< the key phrase, upper case
  int line = 0;
  std::vector<Row> rows;  ///< the non-blank lines below the heading
};

std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

/// One row split into its whitespace-separated items, with where it is for the messages.
struct Fields {
  std::string file;
  int line = 0;
  std::vector<std::string> items;

  std::string where() const { return fmt::format("{}:{}", file, line); }
  [[noreturn]] void fail(const std::string& what) const {
    throw meshes::InputError(fmt::format("{}: {}", where(), what));
  }
  void need(std::size_t count, const char* columns) const {
    if (items.size() < count) fail(fmt::format("expected {} columns ({}), got {}", count, columns, items.size()));
  }
  double number(std::size_t column, const char* name) const {
    const auto value = parse_number(items[column]);
    if (!value) fail(fmt::format("expected a number for {}, got '{}'", name, items[column]));
    return *value;
  }
};

/// The lines of `file` grouped into sections; InputError at a refused or repeated section.
std::vector<Section> read_sections(const std::filesystem::path& file, int& last_line) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw meshes::IoError(fmt::format("{}: cannot read the mooring file", file.string()));
  std::vector<Section> sections(1);  // the front matter
  std::string text;
  last_line = 0;
  while (std::getline(in, text)) {
    ++last_line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find("---") != std::string::npos) {
      std::string heading = text;
      std::transform(heading.begin(), heading.end(), heading.begin(), [](unsigned char c) { return std::toupper(c); });
      Section section;
      section.line = last_line;
      for (const auto& phrase : section_phrases) {
        if (heading.find(phrase.text) == std::string::npos) continue;
        section.kind = phrase.kind;
        section.heading = phrase.text;
        break;
      }
      const auto fail = [&](const std::string& what) {
        throw meshes::InputError(fmt::format("{}:{}: {}", file.string(), last_line, what));
      };
      if (section.kind == SectionKind::Refused)
        fail(
            fmt::format("tdsim cannot model MoorDyn's {} section (rods, bodies, failures, controls and external "
                        "loads); give lines between fixed, vessel and connect points only",
                        section.heading));
      for (const auto& other : sections) {
        if (section.kind != SectionKind::Ignored && other.kind == section.kind)
          fail(fmt::format("a second {} section (the first is at line {})", section.heading, other.line));
      }
      sections.push_back(section);
    } else if (text.find_first_not_of(" \t") != std::string::npos) {
      sections.back().rows.push_back(Row{.line = last_line, .text = text});
    }
  }
  return sections;
}

/// A row's items; MoorDyn's `!`, `#` and `%` start a comment (MAP++'s `#` is data).
Fields split(const std::filesystem::path& file, const Row& row, bool comments) {
  Fields f;
  f.file = file.string();
  f.line = row.line;
  std::string text = row.text;
  if (comments) text = text.substr(0, text.find_first_of("!#%"));
  std::istringstream words(text);
  for (std::string w; words >> w;) f.items.push_back(w);
  return f;
}

/// The data rows of a table: from the first row whose `key_column` (a leading `#` dropped) is a number.
std::vector<Fields> table_rows(const std::filesystem::path& file, const Section& s, std::size_t key_column,
                               bool comments) {
  std::vector<Fields> rows;
  for (const auto& row : s.rows) {
    auto f = split(file, row, comments);
    if (f.items.empty()) continue;
    if (rows.empty()) {
      if (f.items.size() <= key_column) continue;
      std::string_view key = f.items[key_column];
      if (key.starts_with('#')) key.remove_prefix(1);
      if (!parse_number(key)) continue;
    }
    rows.push_back(std::move(f));
  }
  if (rows.empty())
    throw meshes::InputError(fmt::format("{}:{}: the {} section has no data rows", file.string(), s.line, s.heading));
  return rows;
}

double positive(const Fields& f, std::size_t column, const char* name, const char* unit) {
  const double v = f.number(column, name);
  if (!(v > 0.0)) f.fail(fmt::format("expected {} > 0 {}, got {}", name, unit, v));
  return v;
}

int segment_count(const Fields& f, std::size_t column) {
  const double n = f.number(column, "NumSegs");
  if (!(n >= 1.0) || n != std::floor(n) || n > 1000.0)
    f.fail(fmt::format("expected a whole number of segments (NumSegs) from 1 to 1000, got {}", f.items[column]));
  return static_cast<int>(n);
}

/// The parts of a file, and the numbering of its types and points while the rows are read.
class Reader {
 public:
  Reader(const std::filesystem::path& file, double depth) : file_(file), depth_(depth) {
    system_.source = file.string();
    sections_ = read_sections(file, last_line_);
    const Section& types = required(SectionKind::LineTypes, "LINE TYPES (MoorDyn) or LINE DICTIONARY (MAP++)");
    const Section& points =
        required(SectionKind::Points, "POINTS (MoorDyn v2), CONNECTION PROPERTIES (v1) or NODE PROPERTIES (MAP++)");
    const Section& lines = required(SectionKind::Lines, "LINES (MoorDyn v2) or LINE PROPERTIES (v1, MAP++)");
    format_ = detect(points);
    const bool comments = format_ != Format::Map;
    for (const auto& row : table_rows(file_, types, 1, comments)) add_type(row);
    for (const auto& row : table_rows(file_, points, 2, comments)) add_point(row);
    for (const auto& row : table_rows(file_, lines, format_ == Format::MoorDyn2 ? 4 : 2, comments)) add_line(row);
    for (const auto& s : sections_) {
      if (s.kind != SectionKind::Options) continue;
      for (const auto& row : s.rows) {
        // MAP++ reads an option line that begins with a space as a comment.
        if (format_ == Format::Map && (row.text.front() == ' ' || row.text.front() == '\t')) continue;
        const auto f = split(file_, row, comments);
        if (format_ == Format::Map) {
          map_option(f);
        } else {
          moordyn_option(f);
        }
      }
    }
  }

  MooringSystem result() const {
    MooringSystem m = system_;
    for (std::size_t k = 0; k < repeat_deg_.size(); ++k) {
      // MAP++ turns each copy clockwise seen from above (x' = x cos a + y sin a).
      m.add_copy(system_, -repeat_deg_[k] * std::numbers::pi / 180.0, static_cast<int>(k) + 2);
    }
    m.validate(depth_);
    return m;
  }

 private:
  const Section& required(SectionKind kind, const char* names) const {
    for (const auto& s : sections_)
      if (s.kind == kind) return s;
    throw meshes::InputError(
        fmt::format("{}:{}: the file ends without a {} section", file_.string(), last_line_, names));
  }

  /// MoorDyn v2 names its points POINTS; v1 names them CONNECTION PROPERTIES, or NODE PROPERTIES as
  /// MAP++ does, with 12 columns to MAP++'s 10.
  Format detect(const Section& points) const {
    if (points.heading.starts_with("POINT")) return Format::MoorDyn2;
    if (points.heading == "CONNECTION PROPERTIES") return Format::MoorDyn1;
    return table_rows(file_, points, 2, false).front().items.size() >= 12 ? Format::MoorDyn1 : Format::Map;
  }

  void add_type(const Fields& f) {
    MooringLineType t;
    t.name = f.items[0];
    t.where = f.where();
    if (format_ == Format::Map) {
      f.need(9, "LineType Diam MassDenInAir EA CB CIntDamp Ca Cdn Cdt");
    } else if (format_ == Format::MoorDyn1) {
      f.need(9, "Name Diam MassDen EA BA/-zeta Can Cat Cdn Cdt");
    } else if (f.items.size() < 10) {
      f.fail(
          fmt::format("expected the 10 columns of a MoorDyn v2 line type (Name Diam MassDen EA BA/-zeta EI Cd Ca "
                      "CdAx CaAx), got {}: a v1 row (9 columns) in a file whose POINTS section is v2",
                      f.items.size()));
    }
    t.diameter = f.number(1, "Diam");
    t.mass_per_length = f.number(2, format_ == Format::Map ? "MassDenInAir" : "MassDen");
    t.ea = positive(f, 3, "EA", "N");
    if (format_ == Format::Map) {
      // CIntDamp, Ca, Cdn, Cdt: MAP++ does not use them, and its files put −1 where there is none.
      const auto given = [&](std::size_t column, const char* name) { return std::max(f.number(column, name), 0.0); };
      t.seabed_friction = f.number(4, "CB");
      t.internal_damping = given(5, "CIntDamp") * std::numbers::pi * t.diameter * t.diameter / 4.0;  // Pa s → N s
      t.can = given(6, "Ca");
      t.cdn = given(7, "Cdn");
      t.cdt = given(8, "Cdt");
    } else if (format_ == Format::MoorDyn1) {
      t.internal_damping = f.number(4, "BA/-zeta");
      t.can = f.number(5, "Can");
      t.cat = f.number(6, "Cat");
      t.cdn = f.number(7, "Cdn");
      t.cdt = f.number(8, "Cdt");
    } else {
      t.internal_damping = f.number(4, "BA/-zeta");
      f.number(5, "EI");  // bending stiffness: read for its form, not modelled
      t.cdn = f.number(6, "Cd");
      t.can = f.number(7, "Ca");
      t.cdt = f.number(8, "CdAx");
      t.cat = f.number(9, "CaAx");
    }
    if (!type_index_.emplace(t.name, static_cast<int>(system_.types.size())).second)
      f.fail(fmt::format("line type '{}' is given twice", t.name));
    system_.types.push_back(t);
  }

  MooringPoint::Kind map_node_kind(const Fields& f) const {
    const auto type = lower(f.items[1]);
    if (type == "fix" || type == "fixed") return MooringPoint::Kind::Fixed;
    if (type == "vessel") return MooringPoint::Kind::Vessel;
    if (type == "connect") return MooringPoint::Kind::Connect;
    f.fail(fmt::format("unknown node type '{}' (expected Fix, Vessel or Connect)", f.items[1]));
  }

  MooringPoint::Kind moordyn_point_kind(const Fields& f) const {
    const auto type = lower(f.items[1]);
    if (type == "fixed" || type == "fix" || type == "anchor") return MooringPoint::Kind::Fixed;
    if (type == "vessel" || type == "coupled" || type == "fairlead") return MooringPoint::Kind::Vessel;
    if (type == "connect" || type == "free" || type == "point") return MooringPoint::Kind::Connect;
    if (type.starts_with("body") || type.starts_with("turbine"))
      f.fail(
          fmt::format("attachment '{}' needs MoorDyn's bodies, which tdsim does not model; a point on the "
                      "platform is Vessel",
                      f.items[1]));
    f.fail(fmt::format("unknown attachment type '{}' (expected Fixed, Vessel or Connect)", f.items[1]));
  }

  /// An applied force on a point: tdsim has none, so only zero is accepted on a connect point.
  static void no_applied_force(const Fields& f, const MooringPoint& p, std::size_t first) {
    for (std::size_t c = first; c < first + 3; ++c) {
      if (f.items[c].starts_with('#')) continue;  // MAP++: solved
      const double force = f.number(c, "FX, FY and FZ");
      if (p.kind == MooringPoint::Kind::Connect && force != 0.0)
        f.fail(
            fmt::format("tdsim applies no external force to a connect point (got {} N); give a mass M or a "
                        "volume instead",
                        force));
    }
  }

  void add_point(const Fields& f) {
    MooringPoint p;
    p.where = f.where();
    if (format_ == Format::Map) {
      f.need(10, "Node Type X Y Z M B FX FY FZ");
      p.kind = map_node_kind(f);
      p.name = fmt::format("node {}", f.items[0]);
      // A `#` before a connect node's X, Y or Z marks the number as a first guess.
      const auto coordinate = [&](std::size_t c, const char* name) {
        Fields g = f;
        if (p.kind == MooringPoint::Kind::Connect && g.items[c].starts_with('#')) g.items[c].erase(0, 1);
        return g.number(c, name);
      };
      double z = 0.0;
      if (lower(f.items[4]) == "depth") {
        if (!std::isfinite(depth_)) f.fail("Z = depth needs a seabed, but the model's water is infinitely deep");
        z = -depth_;
      } else {
        z = coordinate(4, "Z");
      }
      p.position = {coordinate(2, "X"), coordinate(3, "Y"), z};
      p.mass = f.number(5, "M");
      p.volume = f.number(6, "B");
      no_applied_force(f, p, 7);
    } else {
      const bool v2 = format_ == Format::MoorDyn2 && f.items.size() < 12;
      if (v2) {
        f.need(9, "ID Attachment X Y Z M V CdA CA");
      } else {
        f.need(12, "Node Type X Y Z M V FX FY FZ CdA CA");
      }
      p.kind = moordyn_point_kind(f);
      p.name = fmt::format("point {}", f.items[0]);
      p.position = {f.number(2, "X"), f.number(3, "Y"), f.number(4, "Z")};
      p.mass = f.number(5, "M");
      p.volume = f.number(6, "V");
      if (!v2) no_applied_force(f, p, 7);
      const std::size_t drag = v2 ? 7 : 10;
      p.cd_area = f.number(drag, "CdA");
      p.ca_volume = f.number(drag + 1, "CA") * p.volume;
    }
    if (p.kind != MooringPoint::Kind::Connect) {  // mass, volume and drag belong to free points only
      p.mass = p.volume = p.cd_area = p.ca_volume = 0.0;
    }
    if (!point_index_.emplace(f.items[0], static_cast<int>(system_.points.size())).second)
      f.fail(fmt::format("point ID {} is given twice", f.items[0]));
    system_.points.push_back(p);
  }

  int point(const Fields& f, std::size_t column) const {
    const auto it = point_index_.find(f.items[column]);
    if (it == point_index_.end()) f.fail(fmt::format("unknown point ID '{}'", f.items[column]));
    return it->second;
  }

  void add_line(const Fields& f) {
    MooringLine l;
    l.name = fmt::format("line {}", f.items[0]);
    l.where = f.where();
    std::size_t length_column = 2, from_column = 3;
    if (format_ == Format::Map) {
      f.need(5, "Line LineType UnstrLen NodeAnch NodeFair");
    } else if (format_ == Format::MoorDyn1) {
      f.need(6, "Line LineType UnstrLen NumSegs NodeAnch NodeFair");
      l.segments = segment_count(f, 3);
      from_column = 4;
    } else {
      f.need(6, "ID LineType AttachA AttachB UnstrLen NumSegs");
      l.segments = segment_count(f, 5);
      length_column = 4;
      from_column = 2;
    }
    const auto type = type_index_.find(f.items[1]);
    if (type == type_index_.end()) f.fail(fmt::format("unknown line type '{}'", f.items[1]));
    l.type = type->second;
    l.length = f.number(length_column, "UnstrLen");
    if (!(l.length > 0.0))
      f.fail(fmt::format("expected an unstretched length UnstrLen > 0 m, got {}{}", l.length,
                         format_ == Format::Map ? "" : " (MoorDyn-C's multiple of the end distance is not supported)"));
    l.from = point(f, from_column);
    l.to = point(f, from_column + 1);
    system_.lines.push_back(l);
  }

  void map_option(const Fields& f) {
    if (f.items.empty()) return;  // a line of other white space than blanks and tabs (a form feed)
    const auto key = lower(f.items[0]);
    if (key == "repeat") {
      if (f.items.size() < 2) f.fail("expected REPEAT and one angle or more (degrees)");
      for (std::size_t c = 1; c < f.items.size(); ++c) repeat_deg_.push_back(f.number(c, "the REPEAT angle"));
    } else if (key == "ref_position") {
      f.need(4, "REF_POSITION X Y Z");
      if (f.number(1, "X") != 0.0 || f.number(2, "Y") != 0.0 || f.number(3, "Z") != 0.0)
        f.fail("tdsim's vessel points are where they are with the platform at rest; REF_POSITION must be 0 0 0");
    }  // MAP++'s solver settings: tdsim's catenary has its own
  }

  /// "value key" lines; keys tdsim has no use for (MoorDyn has many) are skipped.
  void moordyn_option(const Fields& f) {
    if (f.items.size() < 2) return;
    auto& o = system_.lumped;
    const auto key = lower(f.items[1]);
    const auto value = [&](bool strictly_positive) {
      const auto v = parse_number(f.items[0]);
      if (!v || !(strictly_positive ? *v > 0.0 : *v >= 0.0))
        f.fail(fmt::format("expected a number {} 0 for {}, got '{}'", strictly_positive ? ">" : ">=", f.items[1],
                           f.items[0]));
      return *v;
    };
    if (key == "dtm") {
      o.dt = value(true);
    } else if (key == "kbot" || key == "kb") {
      o.seabed_stiffness = value(false);
    } else if (key == "cbot" || key == "cb") {
      o.seabed_damping = value(false);
    } else if (key == "dtic") {
      o.settle_check = value(true);
    } else if (key == "tmaxic") {
      o.settle_duration = value(false);
    } else if (key == "cdscaleic") {
      o.settle_drag_scale = value(true);
    } else if (key == "threshic") {
      o.settle_threshold = value(true);
    }
  }

  std::filesystem::path file_;
  double depth_;
  int last_line_ = 0;
  std::vector<Section> sections_;
  Format format_ = Format::Map;
  MooringSystem system_;
  std::map<std::string, int> type_index_, point_index_;
  std::vector<double> repeat_deg_;
};

}  // namespace

MooringSystem read_mooring_file(const std::filesystem::path& file, double depth) {
  return Reader(file, depth).result();
}

}  // namespace tdsim
