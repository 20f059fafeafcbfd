// The voxsurf command: the one place that catches library exceptions and maps them to exit codes
// (the table is cli/ExitCodes.h, documented in docs/farms.md).
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "base/Error.h"
#include "base/OutputError.h"
#include "cli/CommandLine.h"
#include "cli/ExitCodes.h"
#include "cli/FarmCommands.h"
#include "cli/MovieCommand.h"
#include "cli/PreviewCommand.h"
#include "cli/InfoCommand.h"
#include "cli/RenderCommand.h"
#include "cli/Version.h"

int main(int argc, char** argv) {
  using namespace voxsurf;
  namespace code = cli::exitcode;
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const cli::Command cmd = cli::parseCommandLine(args);
    switch (cmd.kind) {
      case cli::Command::Kind::Help:
        std::fputs(cli::usageText(), stdout);
        return code::kSuccess;
      case cli::Command::Kind::Version:
        std::puts("voxsurf " VOXSURF_VERSION);
        return code::kSuccess;
      case cli::Command::Kind::Render:
        cli::runRender(cmd.render);
        return code::kSuccess;
      case cli::Command::Kind::Info:
        cli::runInfo(cmd.render);
        return code::kSuccess;
      case cli::Command::Kind::Verify:
        return cli::runVerify(cmd.render);
      case cli::Command::Kind::Submit:
        cli::runSubmit(cmd.render, cmd.submit);
        return code::kSuccess;
      case cli::Command::Kind::Preview:
        cli::runPreview(cmd.render);
        return code::kSuccess;
      case cli::Command::Kind::Movie:
        cli::runMovie(cmd.render);
        return code::kSuccess;
    }
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "voxsurf: %s\n", e.what());
    return code::kBadInput;
  } catch (const cli::Interrupted& e) {
    std::fprintf(stderr, "voxsurf: %s\n", e.what());
    return e.exitCode;
  } catch (const InputError& e) {
    std::fprintf(stderr, "voxsurf: %s\n", e.what());
    return code::kBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "voxsurf: error: %s (transient: rerun with --resume)\n", e.what());
    return code::kOutputFailed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "voxsurf: error: out of memory (transient: rerun with --resume, with fewer --resident "
                 "steps or on a node with more memory)\n");
    return code::kOutOfMemory;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "voxsurf: error: %s\n", e.what());
    return code::kInternal;
  }
  return code::kInternal;
}
