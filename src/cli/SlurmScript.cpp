#include "cli/SlurmScript.h"

#include <algorithm>

#include "cli/CommandLine.h"
#include "pipeline/TaskSplit.h"

namespace voxsurf::cli {
namespace {

/// "#SBATCH ..." lines from command-line style options: a token starting with '-' starts a line,
/// the tokens after it (its value) join it.
std::vector<std::string> sbatchLines(const std::vector<std::string>& options) {
  std::vector<std::string> lines;
  for (const std::string& o : options) {
    if (lines.empty() || (!o.empty() && o[0] == '-'))
      lines.push_back(o);
    else
      lines.back() += " " + o;
  }
  return lines;
}

/// The option name of an sbatch line ("--time=1:00" -> "--time", "-t 10" -> "-t").
std::string optionName(const std::string& line) {
  return line.substr(0, std::min(line.find('='), line.find(' ')));
}

bool userSets(const std::vector<std::string>& lines, std::initializer_list<const char*> names) {
  for (const std::string& l : lines)
    for (const char* n : names)
      if (optionName(l) == n) return true;
  return false;
}

}  // namespace

int defaultFramesPerTask(std::size_t frames) { return int(std::max<std::size_t>(1, (frames + 999) / 1000)); }

std::string shellWord(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of(
                                       "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                       "0123456789_-+./:=,@%") == std::string::npos;
  if (plain) return s;
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurmScript(const SlurmJob& job) {
  const std::vector<std::string> user = sbatchLines(job.sbatchOptions);
  if (userSets(user, {"--array", "-a"}))
    throw UsageError("submit: the array follows from the frames (" +
                     arrayOption(int((job.frameCount + std::size_t(job.framesPerTask) - 1) /
                                     std::size_t(job.framesPerTask))) +
                     "); size it with --frames-per-task K instead of --array");
  const int tasks =
      int((job.frameCount + std::size_t(job.framesPerTask) - 1) / std::size_t(job.framesPerTask));
  const std::string stem = job.scene.stem().string();

  std::string s = "#!/bin/bash\n";
  s += "# Written by voxsurf submit slurm: " + std::to_string(job.frameCount) + " frames of " +
       job.scene.string() + " in " + std::to_string(tasks) + " tasks of " +
       std::to_string(job.framesPerTask) + " frame" + (job.framesPerTask == 1 ? "" : "s") + ".\n";
  s += "# Submit: sbatch THIS_FILE. Check the result: voxsurf verify (same scene and options).\n";
  s += "# Every task resumes: a requeued task (scontrol requeue, preemption, node failure) or the\n";
  s += "# whole job submitted again renders only frames not complete yet. Exit codes: docs/farms.md.\n";
  std::vector<std::string> own;
  if (!userSets(user, {"--job-name", "-J"})) own.push_back("--job-name=voxsurf-" + stem);
  own.push_back(arrayOption(tasks));
  if (!userSets(user, {"--output", "-o"})) own.push_back("--output=voxsurf-" + stem + "-%A_%a.log");
  if (!userSets(user, {"--open-mode"})) own.push_back("--open-mode=append");
  if (!userSets(user, {"--signal"}))
    own.push_back("--signal=B:TERM@" + std::to_string(job.signalLeadSeconds));
  if (!userSets(user, {"--requeue", "--no-requeue"})) own.push_back("--requeue");
  if (!userSets(user, {"--chdir", "-D"})) own.push_back("--chdir=" + shellWord(job.workDir.string()));
  for (const std::string& l : own) s += "#SBATCH " + l + "\n";
  for (const std::string& l : user) s += "#SBATCH " + l + "\n";
  s += "# exec: SIGTERM (scancel, --signal before the time limit, preemption) reaches voxsurf, which\n";
  s += "# abandons the frame in flight and exits 143 with every written frame complete.\n";
  s += "exec " + shellWord(job.voxsurf.string()) + " render " + shellWord(job.scene.string());
  if (!job.frames.empty()) s += " --frames " + shellWord(job.frames);
  s += " --frames-per-task " + std::to_string(job.framesPerTask) + " --chunk slurm --resume";
  for (const std::string& o : job.renderOptions) s += " " + shellWord(o);
  return s + "\n";
}

}  // namespace voxsurf::cli
