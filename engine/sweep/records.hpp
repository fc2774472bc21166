// The per-run files of a sweep, written by every run and every shard and read back by
// `divesim sweep merge`. Numbers are in shortest round-trip form, so reading gives back the same
// doubles and a summary computed from read records equals one computed from the records in memory.
//
// runs.csv, one row per run in index order:
//   # divesim sweep runs 1
//   index,controller,manoeuvre,disturbance,sample,seed,complete,failures,<run metrics>,plant.<parameter>...
//   17,fuzzy_mrac,dive_10m,current,2,8812...,true,not_settled;broached,323.2,...
// (failures: the kinds met, ';'-separated, empty for a good run; a metric never reached: nan)
//
// traces.csv, two rows per run (depth and pitch on the envelope grid, nan after an early stop,
// padded with nan to the longest case):
//   # divesim sweep traces 1
//   index,quantity,v0,v1,...
//   17,depth_m,5,5.0003,...
//   17,pitch_rad,0,-0.0012,...
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "sweep/plan.hpp"
#include "sweep/run.hpp"

namespace divesim::sweep {

std::string runs_csv(const SweepPlan& plan, std::span<const RunRecord> records);
std::string traces_csv(const SweepPlan& plan, std::span<const RunRecord> records);

// The records of a pair of files written by runs_csv and traces_csv for this plan, in file order.
// Throws InputError (file:line) for anything else: other columns, names not in the plan, a seed
// or sample that does not belong to the index, a run without both trace rows.
std::vector<RunRecord> read_records(const SweepPlan& plan, const std::filesystem::path& runs,
                                    const std::filesystem::path& traces);

}  // namespace divesim::sweep
