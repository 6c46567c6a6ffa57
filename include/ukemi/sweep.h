#pragma once
// Sweeps (`ukemi sweep`, docs/cli.md): every run of a scenario's `vary` lines, each an
// ordinary run into OUT/runs/<index>/ closed by its run.json, optionally one shard of them,
// resumable (runs with a finished run.json are kept). PrepareSweep plans and finds what is
// left, RunSweep runs it; MergeSweep (sweep_merge.h) makes the sweep's files.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/variation.h"
#include "engine/common/error.h"
#include "ukemi/load_options.h"
#include "ukemi/loaded_scene.h"
#include "ukemi/outputs.h"
#include "ukemi/run_observer.h"

namespace ukemi {

/// `--shard K/N`: runs i with i mod N = K.
struct SweepShard {
  size_t index = 0;  ///< K, 0 ≤ K < N
  size_t count = 1;  ///< N ≥ 1
};

/// "K/N" → the shard; nullopt when malformed, N = 0 or K ≥ N.
std::optional<SweepShard> ParseShard(const std::string& text);

/// The number of runs of a scene's `vary` lines; 0 when it has none (or is invalid).
size_t SweepRuns(const LoadedScene& scene);

struct SweepOptions {
  LoadOptions load;     ///< How the scene (and each run, with its `--set` values) is read.
  std::string out_dir;  ///< Empty: DefaultOutDir() of the scenario name.
  SweepShard shard;
  bool timeseries = true;  ///< false: no run writes a timeseries.csv (--no-timeseries).
  int jobs = 1;            ///< Runs simulated at once.
  /// Sees each run (index: the run's); false from RunAdvanced interrupts it (no run.json: a
  /// resumed sweep runs it again). Not owned; null: none.
  RunObserver* observer = nullptr;
};

/// A planned sweep and what is left of it in the output folder.
struct SweepState {
  /// kOk: ready to run; kInvalidInput: the scene is invalid (CheckScene), varies nothing, or
  /// the folder holds another sweep's runs; kRuntimeFailure: the folder cannot be written
  /// (read-only, a path through a file, the same shard being written by another process; in
  /// `messages`).
  ExitCode code = ExitCode::kOk;
  /// To print first, as is: the scene's diagnostics (warnings too) and, when it has no `vary`
  /// line, that error with a hint.
  std::string messages;
  /// The folder holds a run of another sweep: this sentence (name it, suggest another folder).
  std::string error;
  std::string scene_path, scenario;  ///< The file and its scenario's name.
  std::string id;                    ///< The sweep's id (16 hex digits), shared by its shards.
  std::string out_dir;
  SweepShard shard;
  std::vector<Variation> variations;  ///< The scenario's `vary` lines and LoadOptions::variations.
  size_t runs = 0;                    ///< In the whole sweep.
  size_t in_shard = 0;                ///< Of them in this shard.
  size_t finished_before = 0;         ///< Of those, already finished by an earlier invocation,
  size_t failed_before = 0;           ///< of which this many did not pass,
  ExitCode code_before = ExitCode::kOk;  ///< with this worst exit code.
  std::vector<size_t> todo;              ///< The run indices left, in order.
  /// OUT claimed for this shard (lock OUT/shard-K-of-N.lock) while the state lives: a second
  /// process running the same shard into OUT is refused (kRuntimeFailure).
  std::shared_ptr<OutputClaim> claim;
};

/// Loads the scene, checks it as `ukemi check` does (CheckScene: its robot, names, posture,
/// world and controller, and the sweep's first and last runs; invalid: kInvalidInput with the
/// diagnostics in `messages`, nothing written), plans its runs, claims OUT (ClaimOutputFolder:
/// created, locked for this shard), removes this shard's stale run-folder temporaries and reads
/// the run.json files of OUT/runs/: runs with a conclusive record (exit code 0, 1, 2) are kept,
/// the others are to run. Never throws.
SweepState PrepareSweep(const std::string& scene_path, const SweepOptions& options);

/// One run of RunSweep.
struct SweepRunOutcome {
  size_t index = 0;  ///< The run's index in the sweep.
  bool ran = false;  ///< false: not started (RunObserver::StopRequested).
  ExitCode code = ExitCode::kOk;
  /// What to report about it (empty when it passed): "run 3 (push.1.magnitude=150 N): FAILED 1
  /// of 2 expectations", its diagnostics or failure, a run.json that could not be written.
  std::string message;
};

struct SweepStatus {
  /// The worst code of the runs before and now (kInterrupted when one was interrupted);
  /// kRuntimeFailure also when the shard status cannot be written.
  ExitCode code = ExitCode::kOk;
  size_t finished = 0;  ///< Runs of the shard finished, before and now.
  size_t failed = 0;    ///< Of them, those that did not pass.
  size_t in_shard = 0;  ///< SweepState::in_shard.
  /// "error: cannot write the shard status: ...\n" when OUT/shard-K-of-N.json failed.
  std::string messages;

  /// Every run of the shard finished (none left for a resumed sweep).
  bool complete() const { return finished == in_shard; }
};

/// Runs state.todo on options.jobs threads, calling `on_run` for each in order (one call at a
/// time, RunInOrder's `done`), then writes OUT/shard-K-of-N.json (runs, finished, failed,
/// complete). Does not merge. `state` must come from PrepareSweep with code kOk.
SweepStatus RunSweep(const SweepState& state, const SweepOptions& options,
                     const std::function<void(const SweepRunOutcome&)>& on_run);

}  // namespace ukemi
