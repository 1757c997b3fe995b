#include "meshes/hydrodyn.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "meshes/error.hpp"

namespace meshes {

namespace {

std::vector<std::string> tokens_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  return s;
}

// One table of a HydroDyn file: its rows by column name, with the line of each row.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;  // 0-based
};

class HydroDynFile {
 public:
  explicit HydroDynFile(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw IoError(fmt::format("cannot open HydroDyn file '{}'", path.string()));
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", path_.string(), line + 1, what));
  }

  /// The table under the first section line (dashes, then a title) whose title `matches`: a count
  /// line, the column names, a units line, then that many rows.
  template <typename Match>
  Table table(const std::string& title, Match matches) const {
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const std::string line = upper(lines_[i]);
      const auto first = line.find_first_not_of(" \t");
      if (first == std::string::npos || line[first] != '-') continue;
      std::string name = line.substr(first);
      name.erase(0, name.find_first_not_of("- \t"));
      name.erase(name.find_last_not_of("- \t\r") + 1);
      if (!matches(name)) continue;
      if (i + 3 >= lines_.size()) fail(i, fmt::format("the {} table ends after its title", title));
      Table t;
      const auto count_tokens = tokens_of(lines_[i + 1]);
      long count = -1;
      try {
        count = count_tokens.empty() ? -1 : std::stol(count_tokens[0]);
      } catch (const std::exception&) {
      }
      if (count < 0 || count > 100000) fail(i + 1, fmt::format("expected the number of rows of the {} table", title));
      t.columns = tokens_of(lines_[i + 2]);
      for (std::size_t r = 0; r < std::size_t(count); ++r) {
        const std::size_t at = i + 4 + r;
        if (at >= lines_.size()) fail(at, fmt::format("the {} table has {} rows, expected {}", title, r, count));
        t.rows.push_back(tokens_of(lines_[at]));
        t.lines.push_back(at);
      }
      return t;
    }
    throw InputError(fmt::format("{}: no {} table (a '---- {} ----' line)", path_.string(), title, title));
  }

  std::size_t column(const Table& t, const std::string& name, const std::string& title, bool required = true) const {
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      if (upper(t.columns[c]) == upper(name)) return c;
    }
    if (!required) return std::string::npos;
    throw InputError(fmt::format("{}: the {} table has no column '{}'", path_.string(), title, name));
  }

  std::string cell(const Table& t, std::size_t row, std::size_t column, const std::string& name) const {
    if (column >= t.rows[row].size()) fail(t.lines[row], fmt::format("expected a value for {}", name));
    return t.rows[row][column];
  }

  double number(const Table& t, std::size_t row, std::size_t column, const std::string& name) const {
    const std::string text = cell(t, row, column, name);
    try {
      std::size_t used = 0;
      const double value = std::stod(text, &used);
      if (used == text.size()) return value;
    } catch (const std::exception&) {
    }
    fail(t.lines[row], fmt::format("{}: expected a number, found '{}'", name, text));
  }

  long id(const Table& t, std::size_t row, std::size_t column, const std::string& name) const {
    const double value = number(t, row, column, name);
    if (value != std::floor(value)) fail(t.lines[row], fmt::format("{}: expected a whole number", name));
    return static_cast<long>(value);
  }

 private:
  std::filesystem::path path_;
  std::vector<std::string> lines_;
};

}  // namespace

MembersGeometry read_hydrodyn_members(const std::filesystem::path& path) {
  const HydroDynFile file(path);
  const Table joints =
      file.table("MEMBER JOINTS", [](const std::string& n) { return n.rfind("MEMBER JOINTS", 0) == 0; });
  const Table sections = file.table("MEMBER CROSS-SECTION PROPERTIES", [](const std::string& n) {
    return n.find("CROSS-SECTION PROPERTIES") != std::string::npos && n.find("RECTANGULAR") == std::string::npos;
  });
  const Table members = file.table("MEMBERS", [](const std::string& n) { return n == "MEMBERS"; });

  std::map<long, Eigen::Vector3d> joint;
  const std::size_t jid = file.column(joints, "JointID", "MEMBER JOINTS");
  const std::size_t jx = file.column(joints, "Jointxi", "MEMBER JOINTS");
  const std::size_t jy = file.column(joints, "Jointyi", "MEMBER JOINTS");
  const std::size_t jz = file.column(joints, "Jointzi", "MEMBER JOINTS");
  for (std::size_t r = 0; r < joints.rows.size(); ++r) {
    joint[file.id(joints, r, jid, "JointID")] = {file.number(joints, r, jx, "Jointxi"),
                                                 file.number(joints, r, jy, "Jointyi"),
                                                 file.number(joints, r, jz, "Jointzi")};
  }
  std::map<long, double> diameter;
  const std::size_t pid = file.column(sections, "PropSetID", "MEMBER CROSS-SECTION PROPERTIES");
  const std::size_t pd = file.column(sections, "PropD", "MEMBER CROSS-SECTION PROPERTIES");
  for (std::size_t r = 0; r < sections.rows.size(); ++r) {
    const double d = file.number(sections, r, pd, "PropD");
    if (!(d > 0.0)) file.fail(sections.lines[r], fmt::format("PropD must be > 0, found {}", d));
    diameter[file.id(sections, r, pid, "PropSetID")] = d;
  }
  const std::string title = "MEMBERS";
  const std::size_t mid = file.column(members, "MemberID", title), j1 = file.column(members, "MJointID1", title),
                    j2 = file.column(members, "MJointID2", title), p1 = file.column(members, "MPropSetID1", title),
                    p2 = file.column(members, "MPropSetID2", title), pot = file.column(members, "PropPot", title);
  const std::size_t shape = file.column(members, "MSecGeom", title, false);
  MembersGeometry g;
  for (std::size_t r = 0; r < members.rows.size(); ++r) {
    const std::string text = file.cell(members, r, pot, "PropPot"), flag = upper(text);
    const bool potential = flag == "TRUE" || flag == "T" || flag == "1";
    if (!potential && flag != "FALSE" && flag != "F" && flag != "0") {
      file.fail(members.lines[r], fmt::format("PropPot: expected TRUE or FALSE, found '{}'", text));
    }
    if (!potential) continue;
    const long member = file.id(members, r, mid, "MemberID");
    if (shape != std::string::npos && file.id(members, r, shape, "MSecGeom") != 1) {
      file.fail(members.lines[r], fmt::format("member {} is not circular (MSecGeom ≠ 1): only circular members are "
                                              "meshed",
                                              member));
    }
    const auto joint_of = [&](std::size_t c, const char* name) {
      const long id = file.id(members, r, c, name);
      const auto it = joint.find(id);
      if (it == joint.end())
        file.fail(members.lines[r], fmt::format("{} {} is not in the MEMBER JOINTS table", name, id));
      return it->second;
    };
    const auto diameter_of = [&](std::size_t c, const char* name) {
      const long id = file.id(members, r, c, name);
      const auto it = diameter.find(id);
      if (it == diameter.end()) {
        file.fail(members.lines[r], fmt::format("{} {} is not in the cross-section properties", name, id));
      }
      return it->second;
    };
    Member m;
    m.from = joint_of(j1, "MJointID1");
    m.to = joint_of(j2, "MJointID2");
    m.diameter_from = diameter_of(p1, "MPropSetID1");
    m.diameter_to = diameter_of(p2, "MPropSetID2");
    m.where = fmt::format("{}:{} (member {})", path.string(), members.lines[r] + 1, member);
    if (!((m.to - m.from).norm() > 1e-9 * (1.0 + m.from.norm()))) {
      file.fail(members.lines[r], fmt::format("member {} joins a joint to itself", member));
    }
    g.members.push_back(m);
  }
  if (g.members.empty()) {
    throw InputError(fmt::format("{}: no member is modelled by potential flow (PropPot = TRUE)", path.string()));
  }
  return g;
}

}  // namespace meshes
