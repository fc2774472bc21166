#include "sweep/output.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <set>
#include <stdexcept>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/text_file.hpp"
#include "scenario/toml_reader.hpp"
#include "scenario/toml_writer.hpp"
#include "sweep/records.hpp"
#include "sweep/summary.hpp"

namespace divesim::sweep {
namespace {

constexpr std::string_view kShardMagic = "divesim sweep shard 1";

void write_definition(const std::filesystem::path& dir, const SweepFiles& files) {
  common::ensure_writable_directory(dir / "cases");
  common::write_atomically(dir / "plan.toml", plan_toml(files.plan));
  for (std::size_t i = 0; i < files.case_ids.size(); ++i)
    common::write_atomically(dir / "cases" / (files.case_ids[i] + ".toml"), files.case_texts[i]);
}

void write_records(const std::filesystem::path& dir, const SweepPlan& plan,
                   std::span<const RunRecord> records) {
  common::write_atomically(dir / "runs.csv", runs_csv(plan, records));
  common::write_atomically(dir / "traces.csv", traces_csv(plan, records));
}

[[noreturn]] void refuse(const std::filesystem::path& dir, const std::string& message) {
  throw common::InputError({dir.string() + ": " + message});
}

struct ShardOnDisk {
  std::filesystem::path dir;
  ShardSpec shard;
  std::int64_t runs = -1;  // as shard.toml says
  std::string plan_text;
  SweepFiles files;
};

ShardOnDisk read_shard_definition(const std::filesystem::path& dir) {
  ShardOnDisk s;
  s.dir = dir;
  const std::filesystem::path marker = dir / "shard.toml";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(marker, ec))
    refuse(dir, "not a sweep shard (no shard.toml; `divesim sweep --shard K/N -o DIR` writes one)");
  scenario::TomlDocument doc = scenario::TomlDocument::parse_file(marker);
  scenario::TableReader root = doc.root();
  if (root.string("format") != kShardMagic)
    root.error("format", "expected \"" + std::string(kShardMagic) + "\"");
  s.shard.index = root.integer_or("shard", 0, 1, 1000000);
  s.shard.count = root.integer_or("shards", 0, 1, 1000000);
  if (!root.has("shard") || !root.has("shards")) root.table_error("expected the keys shard and shards");
  if (s.shard.index > s.shard.count) root.error("shard", "expected shard <= shards");
  s.runs = root.integer_or("runs", -1, 0, std::numeric_limits<std::int64_t>::max());
  doc.finish();

  s.plan_text = common::read_text_file(dir / "plan.toml");
  s.files.plan = parse_plan(s.plan_text, (dir / "plan.toml").string());
  for (std::size_t c = 0; c < s.files.plan.case_count(); ++c) {
    const std::string id = s.files.plan.case_id(c);
    s.files.case_ids.push_back(id);
    s.files.case_texts.push_back(common::read_text_file(dir / "cases" / (id + ".toml")));
  }
  return s;
}

}  // namespace

ShardSpec parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  ShardSpec s;
  const auto parse = [](std::string_view t, std::int64_t& v) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size() && !t.empty();
  };
  if (slash == std::string_view::npos || !parse(text.substr(0, slash), s.index) ||
      !parse(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count)
    throw std::invalid_argument("expected a shard K/N with 1 <= K <= N (e.g. 3/16), got \"" +
                                std::string(text) + "\"");
  return s;
}

std::vector<std::int64_t> shard_indices(std::int64_t runs, const ShardSpec& shard) {
  std::vector<std::int64_t> out;
  for (std::int64_t i = shard.index - 1; i < runs; i += shard.count) out.push_back(i);
  return out;
}

SweepFiles sweep_files(const SweepDefinition& def) {
  SweepFiles f;
  f.plan = plan_of(def);
  for (const SweepCase& c : def.cases) {
    f.case_ids.push_back(c.id);
    f.case_texts.push_back(c.scenario_toml);
  }
  return f;
}

void write_sweep_result(const std::filesystem::path& dir, const SweepFiles& files,
                        std::span<const RunRecord> records) {
  const SweepSummary summary = summarize_sweep(files.plan, records);  // checks completeness first
  write_definition(dir, files);
  write_records(dir, files.plan, records);
  common::write_atomically(dir / "summary.json", summary_json(files.plan, summary));
  common::write_atomically(dir / "summary.csv", summary_csv(summary));
  common::write_atomically(dir / "envelopes.csv", envelopes_csv(files.plan, records));
}

void write_sweep_shard(const std::filesystem::path& dir, const SweepFiles& files, const ShardSpec& shard,
                       std::span<const RunRecord> records) {
  const std::vector<std::int64_t> expected = shard_indices(files.plan.run_count(), shard);
  if (records.size() != expected.size() ||
      !std::equal(records.begin(), records.end(), expected.begin(),
                  [](const RunRecord& r, std::int64_t i) { return r.index == i; }))
    throw std::invalid_argument("write_sweep_shard: the records are not the runs of shard " +
                                std::to_string(shard.index) + "/" + std::to_string(shard.count));
  write_definition(dir, files);
  write_records(dir, files.plan, records);
  scenario::TomlWriter out;
  out.comment("One shard of a sweep; `divesim sweep merge` combines all shards into the sweep's result.");
  out.string("format", kShardMagic);
  out.integer("shard", shard.index);
  out.integer("shards", shard.count);
  out.integer("runs", static_cast<std::int64_t>(records.size()));
  common::write_atomically(dir / "shard.toml", out.text());  // last: a shard without it is incomplete
}

MergedSweep read_shards(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw common::InputError({"divesim sweep merge: expected at least one shard directory"});
  std::vector<ShardOnDisk> shards;
  for (const auto& d : dirs) shards.push_back(read_shard_definition(d));
  const ShardOnDisk& first = shards.front();
  std::set<std::int64_t> seen;
  for (const ShardOnDisk& s : shards) {
    if (s.plan_text != first.plan_text)
      refuse(s.dir, "plan.toml differs from " + first.dir.string() + "'s: the shards are not of one sweep");
    if (s.files.case_texts != first.files.case_texts)
      refuse(s.dir, "its cases/ differ from " + first.dir.string() +
                        "'s (another sweep, or another vehicle file path)");
    if (s.shard.count != first.shard.count)
      refuse(s.dir, "is a shard of " + std::to_string(s.shard.count) + ", " + first.dir.string() +
                        " one of " + std::to_string(first.shard.count));
    if (!seen.insert(s.shard.index).second)
      refuse(s.dir, "shard " + std::to_string(s.shard.index) + "/" + std::to_string(s.shard.count) +
                        " is given twice");
  }
  if (static_cast<std::int64_t>(seen.size()) != first.shard.count) {
    std::string missing;
    for (std::int64_t k = 1; k <= first.shard.count; ++k)
      if (!seen.contains(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    throw common::InputError({"divesim sweep merge: shards missing: " + missing + " (of " +
                              std::to_string(first.shard.count) + ")"});
  }

  MergedSweep merged;
  merged.files = first.files;
  const SweepPlan& plan = merged.files.plan;
  for (const ShardOnDisk& s : shards) {
    std::vector<RunRecord> records = read_records(plan, s.dir / "runs.csv", s.dir / "traces.csv");
    std::vector<std::int64_t> indices;
    for (const RunRecord& r : records) indices.push_back(r.index);
    if (indices != shard_indices(plan.run_count(), s.shard) ||
        static_cast<std::int64_t>(indices.size()) != s.runs)
      refuse(s.dir, "runs.csv does not hold exactly the runs of shard " + std::to_string(s.shard.index) +
                        "/" + std::to_string(s.shard.count) + " (an interrupted or edited shard?)");
    for (RunRecord& r : records) merged.records.push_back(std::move(r));
  }
  std::sort(merged.records.begin(), merged.records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  return merged;
}

}  // namespace divesim::sweep
