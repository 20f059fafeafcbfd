#pragma once
// The exit codes of the voxsurf command, the one table every command uses (documented in
// docs/farms.md, "Exit codes"). Permanent failures would fail again on retry; transient ones
// may succeed when retried with --resume (a farm can requeue them automatically).
namespace voxsurf::cli::exitcode {

inline constexpr int kSuccess = 0;
inline constexpr int kInternal = 1;       ///< permanent: an unexpected failure (a bug; report it)
inline constexpr int kBadInput = 2;       ///< permanent: bad scene, arguments or input data
inline constexpr int kIncomplete = 3;     ///< `verify`: frames missing, partial or foreign
inline constexpr int kOutputFailed = 74;  ///< transient: an output could not be written (EX_IOERR)
inline constexpr int kOutOfMemory = 75;   ///< transient: out of memory (EX_TEMPFAIL)
inline constexpr int kInterrupted = 130;  ///< transient: SIGINT (128 + 2)
inline constexpr int kTerminated = 143;   ///< transient: SIGTERM (128 + 15): scancel, time limit, preemption

/// True for the codes a retry with --resume may cure.
constexpr bool isTransient(int code) {
  return code == kOutputFailed || code == kOutOfMemory || code == kInterrupted || code == kTerminated;
}

}  // namespace voxsurf::cli::exitcode
