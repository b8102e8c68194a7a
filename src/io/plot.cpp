#include "gaittune/io/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "gaittune/io/files.hpp"

namespace gaittune::io {

namespace {
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

// gnuplot on the script, its standard error to log, without a shell: a path is an argument whatever characters it
// holds. A shell command line lost the apostrophe of --out "it's" (gnuplot's quoting is not the shell's) and so
// wrote no plot. Returns gnuplot's exit code, -1 when it could not be started or did not exit.
int runGnuplot(const std::string& script, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", argument = script;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// gnuplot addresses CSV columns by number; look them up from the header so plots follow the data.
int columnOf(const std::string& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::stringstream hs(header);
  int i = 1;
  for (std::string cell; std::getline(hs, cell, ','); ++i)
    if (cell == name) return i;
  return -1;
}
}  // namespace

bool renderPlot(const std::string& pngPath, const std::vector<PlotPanel>& panels, int width, int height, int columns) {
  if (panels.empty()) return false;
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  if (height <= 0) height = std::max(360, 260 * rows);
  std::ostringstream g;
  g << "set terminal pngcairo size " << width << "," << height << " font 'Sans,9'\n";
  g << "set output " << quote(pngPath) << "\n";
  // The legend right of each panel, outside the axes: inside, it covered curves and points.
  g << "set datafile separator ','\nset key outside right top vertical font ',8'\nset grid\n";
  g << "set multiplot layout " << rows << "," << columns << "\n";
  for (const auto& p : panels) {
    g << "unset logscale\nunset arrow\nunset label\n";
    g << "set title " << quote(p.title) << "\nset xlabel " << quote(p.xlabel) << "\nset ylabel " << quote(p.ylabel)
      << "\n";
    g << (p.logx ? "set logscale x\nset format x '10^{%L}'\n" : "set format x '%g'\n");
    g << (p.logy ? "set logscale y\nset format y '10^{%L}'\n" : "set format y '%g'\n");
    g << "set xrange " << (p.xrange.empty() ? "[*:*]" : p.xrange) << "\n";
    g << "set yrange " << (p.yrange.empty() ? "[*:*]" : p.yrange) << "\n";
    for (size_t k = 0; k < p.verticalLines.size(); ++k) {
      g << "set arrow from " << p.verticalLines[k] << ", graph 0 to " << p.verticalLines[k]
        << ", graph 1 nohead dt 2 lc rgb '#555555'\n";
      if (k < p.verticalLabels.size())
        g << "set label " << quote(p.verticalLabels[k]) << " at " << p.verticalLines[k]
          << ", graph 0.95 offset 0.5,0 font ',8' noenhanced\n";
    }
    g << p.raw << "\n";
    g << "plot ";
    bool first = true;
    for (const auto& s : p.series) {
      const int cx = columnOf(s.csvPath, s.xColumn), cy = columnOf(s.csvPath, s.yColumn);
      if (cx < 0 || cy < 0) {
        std::cerr << "plot: " << s.csvPath << " has no column " << (cx < 0 ? s.xColumn : s.yColumn) << "\n";
        continue;
      }
      g << (first ? "" : ", ") << quote(s.csvPath) << " using " << cx << ":" << cy << " skip 1 with " << s.style
        << " title " << quote(s.title) << " noenhanced " << s.extra;
      first = false;
    }
    if (first) g << "NaN notitle";
    g << "\n";
  }
  g << "unset multiplot\n";
  const std::string script = pngPath + ".gnuplot";
  writeFileAtomic(script, g.str());
  if (runGnuplot(script, pngPath + ".log") != 0) {
    std::cerr << "plot: gnuplot failed for " << pngPath << " (see " << pngPath << ".log)\n";
    return false;
  }
  std::filesystem::remove(pngPath + ".log");
  return true;
}

}  // namespace gaittune::io
