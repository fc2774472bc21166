// What a sweep's runs add up to (docs/sweeps.md): per controller and per case, the distribution of
// every run metric and the failures by kind; the paired comparisons the sweep asks for; and the
// depth and pitch envelopes of every case. A pure function of the plan and the records in index
// order, so a merge of shards gives exactly the bytes of a single run.
//
// Statistics count only the finite values of a metric (a t90 the run never reached is NaN) and say
// how many were missing. Percentiles interpolate linearly between order statistics (Hyndman & Fan
// type 7, numpy's default); std is the sample standard deviation (n - 1).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "sweep/plan.hpp"
#include "sweep/run.hpp"

namespace divesim::sweep {

struct MetricStats {
  std::size_t n = 0;                                                                        // finite values
  std::size_t missing = 0;                                                                  // NaN values
  double mean = 0, std = 0, min = 0, p05 = 0, p25 = 0, p50 = 0, p75 = 0, p95 = 0, max = 0;  // NaN when n = 0
};

MetricStats metric_stats(std::vector<double> values);
// Type-7 percentile of sorted finite values, q in [0, 1].
double percentile(const std::vector<double>& sorted, double q);

struct GroupSummary {
  std::string controller, manoeuvre, disturbance;  // "*" for all of an axis
  std::size_t runs = 0, failed = 0;                // failed: runs with at least one failure kind
  std::vector<std::size_t> failures;               // per failure_kind_names()
  std::vector<MetricStats> metrics;                // per run_metric_names()
};

// One comparison on one manoeuvre x disturbance ("*": all of them pooled): pairs of runs with the
// same sample. A pair is a win when `better`'s metric is lower, or finite where baseline's is NaN.
struct ComparisonSummary {
  std::string better, baseline, metric, manoeuvre, disturbance;
  std::size_t pairs = 0, wins = 0, losses = 0, ties = 0;
  MetricStats difference;  // better - baseline over the pairs where both are finite
  double better_median = 0, baseline_median = 0;
};

struct SweepSummary {
  std::vector<GroupSummary> controllers;       // per controller, all its runs
  std::vector<GroupSummary> cases;             // per case, in case order
  std::vector<ComparisonSummary> comparisons;  // per comparison: each manoeuvre x disturbance, then pooled
};

// records: all of the plan's runs, in index order (throws std::invalid_argument otherwise).
SweepSummary summarize_sweep(const SweepPlan& plan, std::span<const RunRecord> records);

std::string summary_json(const SweepPlan& plan, const SweepSummary& summary);
// One row per group (controllers first, then cases): runs, failures by kind, and for every metric
// n, missing, mean, std, min, p05, p25, p50, p75, p95, max.
std::string summary_csv(const SweepSummary& summary);
// A case's bands over its runs at each envelope time (NaN where no run reached that time).
struct Band {
  std::vector<double> min, p05, p50, p95, max;
};
struct Envelope {
  std::vector<double> t;          // [s]
  std::vector<double> reference;  // depth reference [m]
  Band depth;                     // [m]
  Band pitch;                     // [rad]
  std::size_t runs = 0;
};
Envelope case_envelope(const SweepPlan& plan, std::span<const RunRecord> records, std::size_t case_index);

// One row per case and envelope time: the depth reference and, over the case's runs, the min, 5th,
// 50th and 95th percentile and max of the depth and of the pitch (NaN where no run reached).
std::string envelopes_csv(const SweepPlan& plan, std::span<const RunRecord> records);

}  // namespace divesim::sweep
