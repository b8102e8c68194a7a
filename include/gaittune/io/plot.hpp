// Plots rendered by gnuplot (gnuplot-nox) from CSV files we wrote: one PNG, one or more panels.
#pragma once

#include <string>
#include <vector>

namespace gaittune::io {

struct PlotSeries {
  std::string csvPath;
  std::string xColumn, yColumn;  // column names in the CSV header
  std::string title;
  std::string style = "lines";  // gnuplot "with" clause: lines, points, linespoints, steps
  std::string extra;            // extra gnuplot options for this series, e.g. "dt 2 lc rgb '#cc0000'"
};

struct PlotPanel {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<PlotSeries> series;
  std::vector<double> verticalLines;  // x positions of dashed markers (e.g. the Eq. 58 ground mass)
  std::vector<std::string> verticalLabels;
  std::string xrange, yrange;  // gnuplot ranges "[a:b]" or empty for auto
  std::string raw;             // extra gnuplot commands for the panel (e.g. a unit circle)
};

// Renders panels stacked vertically (or in `columns` columns) into pngPath. Returns false (and says why on
// stderr) if gnuplot is missing or fails: plots are a convenience, never a reason to lose the run's data.
bool renderPlot(const std::string& pngPath, const std::vector<PlotPanel>& panels, int width = 900, int height = 0,
                int columns = 1);

}  // namespace gaittune::io
