#include "core/config_node.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

TEST(ConfigNodePath, ARelativePathIsTakenFromTheGivenFolderAndAnAbsoluteOneIsKept) {
  const ConfigNode root = ConfigNode::parse("{a: sub/x.yaml, b: /etc/hostname}", "c.yaml");
  EXPECT_EQ(root.at("a").as_path("/data/run"), fs::path("/data/run/sub/x.yaml"));
  EXPECT_EQ(root.at("b").as_path("/data/run"), fs::path("/etc/hostname"));
  EXPECT_THROW(root.as_path("/data"), InputError);  // a map is not a path
}

TEST(ConfigNodePath, AnExistingFileIsFoundAndAMissingOneNamesTheKeyAndThePathTried) {
  const fs::path dir =
      fs::temp_directory_path() / ("laylearn-config-node-" + std::to_string(::getpid()));
  fs::create_directories(dir / "folder");
  std::ofstream(dir / "here.yaml") << "x: 1\n";
  const ConfigNode root =
      ConfigNode::parse("here: here.yaml\nmissing: gone.yaml\nfolder: folder\n", "c.yaml");
  EXPECT_EQ(root.at("here").as_existing_file(dir, "a file"), dir / "here.yaml");
  const auto error_of = [&](const char* key) -> std::string {
    try {
      root.at(key).as_existing_file(dir, "an existing thing file");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("missing"),
            "c.yaml:2: key 'missing': expected an existing thing file, found '" +
                (dir / "gone.yaml").string() + "', which does not exist");
  // A folder is not a file.
  EXPECT_NE(error_of("folder").find("key 'folder': expected an existing thing file"),
            std::string::npos)
      << error_of("folder");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace laylearn
