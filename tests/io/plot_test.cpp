// io::renderPlot (io/plot.hpp): gnuplot renders a PNG wherever the user's output folder is, whatever its name holds.
#include "gaittune/io/plot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace gaittune::io {
namespace {

std::string bytesOf(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A folder named with an apostrophe, double quotes, a space, a dollar sign, a backquote and a non-ASCII letter: gnuplot
// was run through a shell command line whose quoting was gnuplot's, which dropped the apostrophe, so no plot was
// written and the run said "gnuplot failed". Each character is one a shell or gnuplot gives a meaning to.
TEST(Plot, RendersIntoAFolderWhoseNameHoldsQuotesAndShellCharacters) {
  const std::string dir = gaittune::testing::uniqueTempDir("plot") + "/it's \"a\" $HOME `x` ü";
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/data.csv";
  std::ofstream(csv) << "t,y\n0,1\n1,4\n2,9\n";
  PlotPanel panel;
  panel.title = "it's a title";
  panel.series = {{csv, "t", "y", "y's curve", "linespoints", ""}};
  const std::string png = dir + "/plot.png";
  ASSERT_TRUE(renderPlot(png, {panel}));
  const std::string bytes = bytesOf(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG") << "a PNG file";
  EXPECT_FALSE(std::filesystem::exists(png + ".log")) << "the log is removed after a success";
  // Nothing was written outside the folder by a half-quoted name: the parent holds only this folder.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(std::filesystem::path(dir).parent_path()))
    ++entries;
  EXPECT_EQ(entries, 1);
}

// A script gnuplot refuses is reported (false, its complaint kept beside the plot), not fatal to the run.
TEST(Plot, AFailingGnuplotReturnsFalseAndKeepsItsLog) {
  const std::string dir = gaittune::testing::uniqueTempDir("plot_fail");
  const std::string csv = dir + "/data.csv";
  std::ofstream(csv) << "t,y\n0,1\n1,2\n";
  PlotPanel panel;
  panel.series = {{csv, "t", "y", "y", "lines", ""}};
  panel.raw = "this is not gnuplot";
  EXPECT_FALSE(renderPlot(dir + "/bad.png", {panel}));
  EXPECT_FALSE(bytesOf(dir + "/bad.png.log").empty()) << "gnuplot's complaint is kept beside the plot";
}

}  // namespace
}  // namespace gaittune::io
