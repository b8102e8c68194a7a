// Numbers as text, one place for the whole tool: machine files (YAML, JSON, CSV) get the shortest decimal that reads
// back to the same double (std::to_chars without a precision: 0.05 is "0.05", not "0.050000000000000003"), people
// (Markdown tables, terminal lines) get a few significant digits.
#pragma once

#include <string>

namespace gaittune::io {

// The shortest text that parses back (strtod, std::stod, yaml-cpp, nlohmann) to exactly v; "nan", "inf", "-inf".
std::string shortest(double v);

// shortest() as a YAML plain scalar: ".nan", ".inf", "-.inf"; an exponent form gets a decimal point ("1.0e-07",
// not "1e-07") so that YAML 1.1 readers (PyYAML, ROS 2 launch files) read a float, not a string.
std::string yamlNumber(double v);

// shortest() with a decimal point always present ("100.0", "1.0e+300"): a double literal in C++, YAML and ROS 2
// parameter files, where "100" would be an integer.
std::string doubleLiteral(double v);

// For people: `digits` significant digits, trailing zeros dropped (0.05 -> "0.05", 1234.56 -> "1235",
// 12345.6 -> "1.235e+04"); NaN -> "n/a", infinities "inf" / "-inf".
std::string significant(double v, int digits = 4);

}  // namespace gaittune::io
