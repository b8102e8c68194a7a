// The build's absolute paths (the source tree, the gaittune binary), for the build-tree binary and the tests,
// benchmarks and fuzz targets. They are functions, defined in the one generated file build_paths.cpp of the build
// folder, rather than -D flags: a flag naming the checkout made every object that had it compile anew in each
// fresh clone (ccache keys on the command line), and CI builds in a fresh clone. Forced in with -include.
#pragma once

extern "C" const char* gaittune_source_dir();
extern "C" const char* gaittune_binary_path();

#define GAITTUNE_SOURCE_DIR gaittune_source_dir()
#define GAITTUNE_BINARY gaittune_binary_path()
