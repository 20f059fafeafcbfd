#pragma once
// The rows of docs/bad-inputs.md (BadInputTableTest.cpp runs them): one broken input each, the
// files that make it, the command, and what voxsurf must answer.
#include <map>
#include <string>
#include <vector>

namespace voxsurf::test {

struct BadInput {
  std::string input;                         ///< what the user gave, for the table
  std::string does;                          ///< what voxsurf does about it, for the table
  std::map<std::string, std::string> files;  ///< replace or add to defaultBadInputFiles()
  std::vector<std::string> args;             ///< the voxsurf command line
  int exitCode = 2;
  std::string expect;  ///< part of the first line of stderr
};

/// grid.vtk (3 x 3 x 3, values 0..1), cube.obj (closed cube inside it) and scene.yaml
/// rendering both at 16 x 12 into out/a.exr.
std::map<std::string, std::string> defaultBadInputFiles();

std::vector<BadInput> badInputCases();

}  // namespace voxsurf::test
