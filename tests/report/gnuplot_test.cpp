// The one gnuplot runner (report/gnuplot.hpp): a script's relative paths start in the directory
// it is run in, a failing script names itself, the program is found as documented.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "report/gnuplot.hpp"

namespace laylearn {
namespace {
namespace fs = std::filesystem;

class Gnuplot : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gnuplot-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    ::unsetenv("LAYLEARN_GNUPLOT");
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(Gnuplot, RunsAScriptInItsDirectoryWithRelativePaths) {
  write("xy.dat", "0 1\n1 2\n2 0\n");
  write("plot.gp", "set terminal svg size 200,100\nset output 'out.svg'\nplot 'xy.dat' with lines\n");
  run_gnuplot(gnuplot_program(), "plot.gp", dir_);
  std::ifstream svg(dir_ / "out.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
}

TEST_F(Gnuplot, AFailingScriptIsAPlotErrorNamingIt) {
  write("bad.gp", "plot 'no-such-file.dat'\n");
  try {
    run_gnuplot(gnuplot_program(), "bad.gp", dir_);
    FAIL();
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("exit status"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find((dir_ / "bad.gp").string()), std::string::npos) << e.what();
  }
}

TEST_F(Gnuplot, TheProgramIsLaylearnGnuplotWhenSetElseGnuplotOnPath) {
  EXPECT_EQ(gnuplot_program().filename(), "gnuplot");
  ::setenv("LAYLEARN_GNUPLOT", "/opt/my/gnuplot", 1);
  EXPECT_EQ(gnuplot_program(), fs::path("/opt/my/gnuplot"));
  ::setenv("LAYLEARN_GNUPLOT", "no-such-gnuplot-program", 1);
  EXPECT_THROW(gnuplot_program(), PlotError);
}

TEST(GnuplotQuoted, DoublesQuotesAndDropsNewlines) {
  EXPECT_EQ(gnuplot_quoted("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quoted("a\nb"), "'ab'");
  EXPECT_EQ(gnuplot_quoted(""), "''");
}

}  // namespace
}  // namespace laylearn
