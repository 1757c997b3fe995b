// --set overrides (ConfigNode::load_file_with_overrides): a new `type` replaces the map's other keys,
// a key path through a text value or a list is one sentence naming the file and line, and an error
// in a value an override gave names the override.
#include <gtest/gtest.h>

#include <fstream>

#include "helpers.hpp"
#include "meshes/config.hpp"
#include "meshes/error.hpp"

namespace {

// One per test process (ctest runs the tests of this file side by side).
std::filesystem::path model_file() {
  static const auto path = [] {
    const auto dir = test::scratch_dir("meshes-config-" + std::to_string(::getpid()));
    std::ofstream(dir / "model.yaml") << "substructure: substructure.yaml\n"
                                         "waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0}\n"
                                         "headings_deg: [0, 30]\n";
    return dir / "model.yaml";
  }();
  return path;
}

std::vector<std::string> wave_keys(const std::vector<std::string>& overrides) {
  return meshes::ConfigNode::load_file_with_overrides(model_file(), overrides).child("waves").keys();
}

std::string refusal(const std::string& assignment) {
  try {
    meshes::ConfigNode::load_file_with_overrides(model_file(), {assignment});
  } catch (const meshes::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(ConfigOverrides, ANewTypeKeepsOnlyTheKeysGivenBySet) {
  using Keys = std::vector<std::string>;
  EXPECT_EQ(wave_keys({"waves.type=elevation", "waves.file=rec.txt"}), (Keys{"type", "file"}));
  EXPECT_EQ(wave_keys({"waves.file=rec.txt", "waves.type=elevation"}), (Keys{"type", "file"}));  // either order
  EXPECT_EQ(wave_keys({"waves.type=still"}), (Keys{"type"}));
  EXPECT_EQ(wave_keys({"waves.type=still", "waves.heading_deg=30"}), (Keys{"type", "heading_deg"}));
  // The same type, or no type before: the other keys stay.
  EXPECT_EQ(wave_keys({"waves.type=jonswap", "waves.hs=2"}), (Keys{"type", "hs", "tp", "gamma", "heading_deg"}));
  const auto root = meshes::ConfigNode::load_file_with_overrides(model_file(), {"mooring.type=linear"});
  EXPECT_EQ(root.child("mooring").keys(), (Keys{"type"}));
  EXPECT_EQ(root.child("waves").number("hs"), 3.6);
}

TEST(ConfigOverrides, AKeyInsideATextValueOrAListIsOneSentence) {
  const auto scalar = refusal("substructure.water.depth=320");
  EXPECT_NE(scalar.find("--set substructure.water.depth=320: "), std::string::npos) << scalar;
  EXPECT_NE(scalar.find("model.yaml:1: substructure is 'substructure.yaml', not a map, so it has no key 'water'; "
                        "--set changes the keys of model.yaml, not those of the files it names"),
            std::string::npos)
      << scalar;
  const auto list = refusal("headings_deg.first=10");
  EXPECT_NE(list.find("model.yaml:3: headings_deg is a list, not a map, so it has no key 'first'"), std::string::npos)
      << list;
  EXPECT_EQ(list.find("files it names"), std::string::npos) << list;
  EXPECT_NE(refusal("waves.hs.value=1").find("model.yaml:2: waves.hs is '3.6', not a map"), std::string::npos);
}

TEST(ConfigOverrides, AnErrorInAValueSetBySetNamesTheOverride) {
  // A value from --set has no line in the file: the message names the override, for its key and
  // for any key inside it; the keys of the file keep their lines, and the last override of a key wins.
  const auto message = [](const std::vector<std::string>& overrides, const std::string& key) {
    const auto waves = meshes::ConfigNode::load_file_with_overrides(model_file(), overrides).child("waves");
    try {
      (void)waves.positive(key);
    } catch (const meshes::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto direct = message({"waves.hs=-1"}, "hs");
  EXPECT_NE(direct.find("model.yaml, --set waves.hs=-1: waves.hs: expected a positive number, got -1"),
            std::string::npos)
      << direct;
  const auto inside = message({"waves={type: jonswap, hs: -2, tp: 10}"}, "hs");
  EXPECT_NE(inside.find("model.yaml, --set waves={type: jonswap, hs: -2, tp: 10}: waves.hs: expected a positive"),
            std::string::npos)
      << inside;
  const auto last = message({"waves.hs=-1", "waves.hs=-3"}, "hs");
  EXPECT_NE(last.find("--set waves.hs=-3: waves.hs"), std::string::npos) << last;
  const auto root = meshes::ConfigNode::load_file_with_overrides(model_file(), {"waves.tp=-1"});
  EXPECT_EQ(root.child("headings_deg").where(), model_file().string() + ":3: headings_deg");
}
