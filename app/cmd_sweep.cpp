// divesim sweep SWEEP.toml -o DIR [--shard K/N] [--threads N] [--samples N]: a Monte Carlo sweep
// (docs/sweeps.md) on all cores; DIR gets the per-run table, the summaries and the envelopes, or, with
// --shard, one shard of them. divesim sweep merge SHARD_DIR... -o DIR combines shards into exactly the
// bytes of a single run. divesim sweep SWEEP.toml --run I -o DIR repeats run I with its full
// telemetry (telemetry.csv, scenario.toml, metrics.json), as `divesim run` writes them.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "app/cli_support.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "common/atomic_file.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "scenario/scenario_file.hpp"
#include "sim/run_output.hpp"
#include "sweep/definition.hpp"
#include "sweep/output.hpp"
#include "sweep/run.hpp"
#include "sweep/summary.hpp"
#include "telemetry/metrics.hpp"
#ifdef DIVESIM_HAVE_RENDER
#include "app/graphics_module.hpp"
#endif

namespace divesim::app {
namespace {

struct SweepOptions {
  std::string sweep;
  std::string output;
  std::string shard;
  unsigned threads = 0;
  std::int64_t samples = 0;
  std::int64_t run = -1;
  bool quiet = false;
};

struct MergeOptions {
  std::vector<std::string> shards;
  std::string output;
};

void prepare_output(const std::filesystem::path& dir) {
  try {
    common::ensure_writable_directory(dir);
  } catch (const common::OutputError& e) {
    bad_input("sweep", e.what());
  }
}

std::size_t metric(std::string_view name) {
  const auto& names = sweep::run_metric_names();
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// The table a person reads first: per controller, failures and the medians that matter, then the
// pooled comparisons.
void print_summary(const sweep::SweepPlan& plan, const sweep::SweepSummary& s) {
  std::printf("%-24s %6s %7s %10s %10s %12s %12s\n", "controller", "runs", "failed", "t90 p50", "IAE p50",
              "|e_ss| p95", "pitch p95");
  std::printf("%-24s %6s %7s %10s %10s %12s %12s\n", "", "", "", "[s]", "[m s]", "[m]", "[deg]");
  for (const sweep::GroupSummary& g : s.controllers) {
    std::printf("%-24s %6zu %7zu %10s %10s %12s %12s\n", g.controller.c_str(), g.runs, g.failed,
                fixed(g.metrics[metric("t90_s")].p50, 1).c_str(),
                fixed(g.metrics[metric("iae_m_s")].p50, 0).c_str(),
                fixed(g.metrics[metric("abs_steady_error_m")].p95, 3).c_str(),
                fixed(common::rad_to_deg(g.metrics[metric("pitch_excursion_rad")].p95), 2).c_str());
  }
  for (const sweep::ComparisonSummary& c : s.comparisons) {
    if (c.manoeuvre != "*" || c.disturbance != "*") continue;
    std::printf(
        "%s vs %s on %s: lower in %zu of %zu paired runs (%zu higher, %zu equal); median %s vs %s, "
        "median difference %s\n",
        c.better.c_str(), c.baseline.c_str(), c.metric.c_str(), c.wins, c.pairs, c.losses, c.ties,
        common::format_number(c.better_median).c_str(), common::format_number(c.baseline_median).c_str(),
        common::format_number(c.difference.p50).c_str());
  }
  (void)plan;
}

// envelope_depth.png and envelope_pitch.png beside envelopes.csv, when this build can draw them. The
// drawing needs GL, so it is done by the graphics module, loaded here and only here: a shard (which
// writes no envelopes) or a sweep in a build without rendering loads no GL library. False when the
// module cannot be loaded (its message printed): the tables are written, the figures are not.
bool write_envelope_figures(const std::filesystem::path& dir, const sweep::SweepPlan& plan,
                            std::span<const sweep::RunRecord> records) {
#ifdef DIVESIM_HAVE_RENDER
  const GraphicsModule* module = load_graphics_module("sweep");
  if (module == nullptr) {
    std::cerr
        << "divesim sweep: no envelope figures; the tables are written (envelopes.csv holds the bands)\n";
    return false;
  }
  std::cout << "figures";
  for (const auto& file : module->write_envelope_figures(dir, plan, records))
    std::cout << " " << file.filename().string();
  std::cout << "\n";
#else
  (void)dir, (void)plan, (void)records;
  std::cout << "no envelope figures: this build has no rendering (DIVESIM_RENDER=OFF); envelopes.csv holds "
               "the bands\n";
#endif
  return true;
}

unsigned thread_count(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

// One run with everything `divesim run` would write.
void write_single_run(const sweep::SweepDefinition& def, std::int64_t index,
                      const std::filesystem::path& dir) {
  if (index >= def.run_count())
    bad_input("sweep", "--run " + std::to_string(index) + ": the sweep has runs 0.." +
                           std::to_string(def.run_count() - 1));
  const scenario::Scenario scenario = sweep::run_scenario(def, index);
  telemetry::Telemetry telemetry;
  const sweep::RunRecord r = sweep::run_one(def, index, &telemetry);
  sim::write_run_output(dir, scenario, telemetry, def.final_window);
  std::cout << "run " << index << ": case " << def.cases[r.case_index].id << ", sample " << r.sample
            << ", seed " << r.seed << (r.failures.empty() ? "" : ", failed:");
  for (const auto& f : r.failures) std::cout << " " << f;
  const sim::RunOutputPaths paths = sim::run_output_paths(dir);
  std::cout << "\noutputs " << paths.telemetry.string() << ", " << paths.scenario.string() << ", "
            << paths.metrics.string() << "\n";
  if (!telemetry.complete) throw Exit(kExitIncomplete);
}

void run(const SweepOptions& opt) {
  install_interrupt_handlers();
  sweep::SweepDefinition def = sweep::load_sweep(opt.sweep);
  if (opt.samples > 0) def.samples = opt.samples;
  std::optional<sweep::ShardSpec> shard;
  if (!opt.shard.empty()) {
    try {
      shard = sweep::parse_shard(opt.shard);
    } catch (const std::invalid_argument& e) {
      bad_input("sweep", std::string("--shard: ") + e.what());
    }
  }
  const std::filesystem::path dir(opt.output);
  prepare_output(dir);
  if (opt.run >= 0) return write_single_run(def, opt.run, dir);

  const std::vector<std::int64_t> indices =
      sweep::shard_indices(def.run_count(), shard.value_or(sweep::ShardSpec{}));
  const unsigned threads = thread_count(opt.threads);
  const bool show_progress = !opt.quiet && ::isatty(STDERR_FILENO);
  std::cout << "sweep " << def.name << ": " << def.controllers.size() << " controllers x "
            << def.manoeuvres.size() << " manoeuvres x " << def.disturbances.size() << " disturbances x "
            << def.samples << " samples = " << def.run_count() << " runs";
  if (shard)
    std::cout << "; shard " << shard->index << "/" << shard->count << ": " << indices.size() << " runs";
  std::cout << " on " << threads << " threads\n";

  const auto start = std::chrono::steady_clock::now();
  std::vector<sweep::RunRecord> records;
  try {
    records = sweep::run_sweep(
        def, indices, threads,
        [&](std::size_t done, std::size_t total) {
          if (show_progress) std::fprintf(stderr, "\r%s: %zu / %zu runs", def.name.c_str(), done, total);
        },
        [] { return interrupt_signal() != 0; });
  } catch (const sweep::SweepInterrupted&) {
    if (show_progress) std::fputc('\n', stderr);
    std::cerr << "divesim sweep: interrupted by " << interrupt_name(interrupt_signal())
              << "; nothing written (a shard of the sweep, --shard K/N, is a shorter piece of work)\n";
    throw Exit(kExitInterrupted);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show_progress) std::fputc('\n', stderr);

  const sweep::SweepFiles files = sweep::sweep_files(def);
  bool figures_written = true;
  if (shard) {
    sweep::write_sweep_shard(dir, files, *shard, records);
  } else {
    sweep::write_sweep_result(dir, files, records);
    figures_written = write_envelope_figures(dir, files.plan, records);
    print_summary(files.plan, sweep::summarize_sweep(files.plan, records));
  }
  std::size_t failed = 0;
  for (const auto& r : records) failed += r.failures.empty() ? 0u : 1u;
  std::cout << "simulated " << records.size() << " runs in " << fixed(wall, 1) << " s wall (" << failed
            << " with failures); outputs in " << dir.string() << "\n";
  if (!figures_written) throw Exit(kExitFailure);
}

void merge(const MergeOptions& opt) {
  std::vector<std::filesystem::path> dirs(opt.shards.begin(), opt.shards.end());
  const sweep::MergedSweep merged = sweep::read_shards(dirs);
  const std::filesystem::path dir(opt.output);
  prepare_output(dir);
  sweep::write_sweep_result(dir, merged.files, merged.records);
  const bool figures_written = write_envelope_figures(dir, merged.files.plan, merged.records);
  print_summary(merged.files.plan, sweep::summarize_sweep(merged.files.plan, merged.records));
  std::cout << "merged " << dirs.size() << " shards, " << merged.records.size() << " runs, into "
            << dir.string() << "\n";
  if (!figures_written) throw Exit(kExitFailure);
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto opt = std::make_shared<SweepOptions>();
  auto merge_opt = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Monte Carlo sweep: controllers x manoeuvres x disturbances x samples (docs/sweeps.md)");
  cmd->require_subcommand(0, 1);
  cmd->add_option("sweep", opt->sweep, "sweep file (e.g. assets/sweeps/uncertainty.toml)");
  cmd->add_option("-o,--output", opt->output, "output directory (created if missing)");
  cmd->add_option("--shard", opt->shard, "run only shard K of N (runs i with i % N == K - 1), e.g. 3/16");
  cmd->add_option("--threads", opt->threads, "worker threads (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--samples", opt->samples,
                  "override the sweep's samples per case (a quicker, smaller sweep)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000}));
  cmd->add_option("--run", opt->run, "repeat one run (its index in runs.csv) with full telemetry")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  cmd->add_flag("-q,--quiet", opt->quiet, "no progress display on stderr");

  CLI::App* merge_cmd =
      cmd->add_subcommand("merge", "Combine the shard directories of one sweep into its result");
  merge_cmd->add_option("shards", merge_opt->shards, "shard directories (written by --shard K/N)")
      ->required();
  merge_cmd->add_option("-o,--output", merge_opt->output, "output directory (created if missing)")
      ->required();
  merge_cmd->callback([merge_opt] { merge(*merge_opt); });

  cmd->callback([cmd, merge_cmd, opt] {
    if (cmd->got_subcommand(merge_cmd)) return;
    if (opt->sweep.empty()) throw CLI::RequiredError("sweep file");
    if (opt->output.empty()) throw CLI::RequiredError("--output");
    run(*opt);
  });
}

}  // namespace divesim::app
