#include "shapefn/modes_file.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fstream>
#include <sstream>

#include "meshes/error.hpp"

namespace shapefn {

std::string to_string(ModeSymmetry symmetry) {
  switch (symmetry) {
    case ModeSymmetry::Symmetric:
      return "symmetric";
    case ModeSymmetry::Antisymmetric:
      return "antisymmetric";
    case ModeSymmetry::Breaks:
      return "breaks";
    case ModeSymmetry::None:
      break;
  }
  return "none";
}

namespace {

ModeSymmetry symmetry_from(const std::string& word) {
  for (auto s : {ModeSymmetry::None, ModeSymmetry::Symmetric, ModeSymmetry::Antisymmetric, ModeSymmetry::Breaks}) {
    if (to_string(s) == word) return s;
  }
  throw std::invalid_argument(word);
}

[[noreturn]] void fail_at(const std::filesystem::path& path, int line, const std::string& what) {
  throw meshes::InputError(fmt::format("{}:{}: {}", path.string(), line, what));
}

}  // namespace

void write_modes(std::ostream& out, const ModesFile& file) {
  fmt::print(out, "# shapefn modes v1: generalized-mode shapes at panel centroids (m per unit coordinate)\n");
  fmt::print(out, "panels {} modes {}\n", file.centroids.size(), file.modes.size());
  for (const auto& r : file.modes) {
    const auto& m = r.mode;
    fmt::print(out, "mode {} {} {} {:.12g} {:.12g} {:.12g} {:.12g} {:.12g} {:.12g}\n", m.name,
               m.kind == ModeKind::Rotation ? "rotation" : "translation", r.component_name, m.point.x(), m.point.y(),
               m.point.z(), m.axis.x(), m.axis.y(), m.axis.z());
  }
  for (const auto& r : file.modes) {
    fmt::print(out, "symmetry {} {} {}\n", r.mode.name, to_string(r.xz), to_string(r.yz));
  }
  for (std::size_t i = 0; i < file.centroids.size(); ++i) {
    const auto& c = file.centroids[i];
    fmt::print(out, "{} {:.10e} {:.10e} {:.10e}", i + 1, c.x(), c.y(), c.z());
    for (const auto& u : file.shapes[i]) fmt::print(out, " {:.10e} {:.10e} {:.10e}", u.x(), u.y(), u.z());
    fmt::print(out, "\n");
  }
}

ModesFile read_modes(const std::filesystem::path& path, long expected_panels) {
  std::ifstream in(path);
  if (!in) throw meshes::IoError(fmt::format("cannot open '{}'", path.string()));
  int line_number = 0;
  std::string line;
  const auto fail = [&](const std::string& what) { fail_at(path, line_number, what); };
  const auto next = [&]() -> std::istringstream {
    while (std::getline(in, line)) {
      ++line_number;
      const auto first = line.find_first_not_of(" \t\r");
      if (first != std::string::npos && line[first] != '#') return std::istringstream(line);
    }
    fail_at(path, line_number + 1, "unexpected end of file");
  };
  ModesFile file;
  std::string word_panels, word_modes;
  long panels = -1, count = -1;
  auto header = next();
  if (!(header >> word_panels >> panels >> word_modes >> count) || word_panels != "panels" || word_modes != "modes" ||
      panels < 0 || count < 0) {
    fail("expected 'panels <NP> modes <NM>'");
  }
  if (expected_panels >= 0 && panels != expected_panels) {
    fail(fmt::format("the modes file has {} panels but the mesh has {}", panels, expected_panels));
  }
  for (long j = 0; j < count; ++j) {
    auto s = next();
    std::string word, kind;
    ModeRecord r;
    if (!(s >> word >> r.mode.name >> kind >> r.component_name >> r.mode.point.x() >> r.mode.point.y() >>
          r.mode.point.z() >> r.mode.axis.x() >> r.mode.axis.y() >> r.mode.axis.z()) ||
        word != "mode" || (kind != "rotation" && kind != "translation")) {
      fail("expected 'mode <name> <rotation|translation> <component> <px> <py> <pz> <ex> <ey> <ez>'");
    }
    r.mode.kind = kind == "rotation" ? ModeKind::Rotation : ModeKind::Translation;
    file.modes.push_back(r);
  }
  for (long j = 0; j < count; ++j) {
    auto s = next();
    std::string word, name, xz, yz;
    if (!(s >> word >> name >> xz >> yz) || word != "symmetry" || name != file.modes[j].mode.name) {
      fail(fmt::format("expected 'symmetry {} <xz> <yz>'", file.modes[j].mode.name));
    }
    try {
      file.modes[j].xz = symmetry_from(xz);
      file.modes[j].yz = symmetry_from(yz);
    } catch (const std::invalid_argument&) {
      fail("a symmetry is one of none, symmetric, antisymmetric, breaks");
    }
  }
  for (long i = 0; i < panels; ++i) {
    auto s = next();
    long index = 0;
    Eigen::Vector3d c;
    if (!(s >> index >> c.x() >> c.y() >> c.z()) || index != i + 1) fail(fmt::format("expected panel {}", i + 1));
    std::vector<Eigen::Vector3d> shapes(count);
    for (auto& u : shapes) {
      if (!(s >> u.x() >> u.y() >> u.z())) fail(fmt::format("panel {} needs {} numbers", i + 1, 4 + 3 * count));
    }
    file.centroids.push_back(c);
    file.shapes.push_back(shapes);
  }
  std::string rest;
  while (std::getline(in, rest)) {
    ++line_number;
    if (rest.find_first_not_of(" \t\r") != std::string::npos) {
      fail(fmt::format("more panel lines than the {} the header announces", panels));
    }
  }
  return file;
}

}  // namespace shapefn
