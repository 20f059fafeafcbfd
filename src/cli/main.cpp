// The voxsurf command: the one place that catches library exceptions and maps them to exit codes.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "base/Error.h"
#include "cli/CommandLine.h"
#include "cli/MovieCommand.h"
#include "cli/PreviewCommand.h"
#include "cli/RenderCommand.h"
#include "cli/Version.h"

int main(int argc, char** argv) {
  using namespace voxsurf;
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const cli::Command cmd = cli::parseCommandLine(args);
    switch (cmd.kind) {
      case cli::Command::Kind::Help:
        std::fputs(cli::usageText(), stdout);
        return 0;
      case cli::Command::Kind::Version:
        std::puts("voxsurf " VOXSURF_VERSION);
        return 0;
      case cli::Command::Kind::Render:
        cli::runRender(cmd.render);
        return 0;
      case cli::Command::Kind::Info:
        cli::runInfo(cmd.render);
        return 0;
      case cli::Command::Kind::Preview:
        cli::runPreview(cmd.render);
        return 0;
      case cli::Command::Kind::Movie:
        cli::runMovie(cmd.render);
        return 0;
    }
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "voxsurf: %s\n", e.what());
    return 2;
  } catch (const cli::Interrupted& e) {
    std::fprintf(stderr, "voxsurf: %s\n", e.what());
    return e.exitCode;
  } catch (const InputError& e) {
    std::fprintf(stderr, "voxsurf: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
