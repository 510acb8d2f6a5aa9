#pragma once
// Internal to the core's fault scans (scan.cpp, reliability.cpp): the one way a
// fault set is judged (docs/scan.md): against the nominal mechanism's
// task reference, by the fast path or, with --method dense, SolveDense.
#include "ocmb/analysis/set_evaluator.hpp"

namespace ocmb {

/// The reference every fault set of a scan is measured against.
TaskReference ScanReference(const Mechanism& mechanism, const Options& options);
/// The same from the nominal kinematics (Solve of no fault), when the caller has them.
TaskReference ScanReference(const Mechanism& mechanism, const Kinematics& nominal, const Options& options);

/// The figures and verdict of the faulted `state`.
SetFigures ScanFigures(SetEvaluator& analyzer, const Mechanism& mechanism, const FaultedState& state,
                                  const TaskReference& reference, const Options& options);

}  // namespace ocmb
