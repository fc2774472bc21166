#include "sweep/records.hpp"

#include <algorithm>
#include <charconv>
#include <map>

#include "common/input_error.hpp"
#include "common/number_format.hpp"
#include "common/text_file.hpp"

namespace divesim::sweep {
namespace {

constexpr std::string_view kRunsMagic = "# divesim sweep runs 1";
constexpr std::string_view kTracesMagic = "# divesim sweep traces 1";

std::string runs_header(const SweepPlan& plan) {
  std::string h = "index,controller,manoeuvre,disturbance,sample,seed,complete,failures";
  for (std::string_view m : run_metric_names()) common::append_csv_field(h, m);
  for (const std::string& p : plan.perturbed) common::append_csv_field(h, "plant." + p);
  return h;
}

std::size_t trace_width(const SweepPlan& plan) {
  std::size_t w = 0;
  for (std::size_t c = 0; c < plan.case_count(); ++c) w = std::max(w, plan.envelope_times(c).size());
  return w;
}

std::string traces_header(const SweepPlan& plan) {
  std::string h = "index,quantity";
  const std::size_t w = trace_width(plan);
  for (std::size_t k = 0; k < w; ++k) {
    h += ",v";
    h += std::to_string(k);
  }
  return h;
}

void append_trace(std::string& out, std::int64_t index, std::string_view quantity,
                  const std::vector<double>& v, std::size_t width) {
  out += std::to_string(index);
  out += ',';
  out += quantity;
  for (std::size_t k = 0; k < width; ++k) {
    out += ',';
    out += k < v.size() ? common::format_number(v[k]) : "nan";
  }
  out += '\n';
}

std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(sep, start);
    out.push_back(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return out;
    start = end + 1;
  }
}

// Lines of a file with their 1-based numbers, comments and the trailing empty line left out.
struct Line {
  std::uint32_t number;
  std::string_view text;
};

class RecordFile {
 public:
  RecordFile(const std::filesystem::path& path, std::string_view magic)
      : name_(path.string()), text_(common::read_text_file(path)) {
    std::uint32_t n = 0;
    std::size_t start = 0;
    while (start < text_.size()) {
      const std::size_t end = text_.find('\n', start);
      std::string_view line(text_.data() + start, (end == std::string::npos ? text_.size() : end) - start);
      ++n;
      if (n == 1 && line != magic) fail(1, "expected the first line \"" + std::string(magic) + "\"");
      if (!line.empty() && line.front() != '#') lines_.push_back({n, line});
      if (end == std::string::npos) break;
      start = end + 1;
    }
    if (n == 0) fail(1, "expected the first line \"" + std::string(magic) + "\", the file is empty");
  }

  [[noreturn]] void fail(std::uint32_t line, const std::string& message) const {
    throw common::InputError({common::location_prefix(name_, line, 0) + message});
  }
  const std::vector<Line>& lines() const { return lines_; }

 private:
  std::string name_;
  std::string text_;
  std::vector<Line> lines_;
};

template <class Int>
bool parse_integer(std::string_view s, Int& out) {
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc{} && res.ptr == s.data() + s.size() && !s.empty();
}

std::size_t find_index(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? names.size() : static_cast<std::size_t>(it - names.begin());
}

}  // namespace

std::string runs_csv(const SweepPlan& plan, std::span<const RunRecord> records) {
  std::string out(kRunsMagic);
  out += '\n';
  out += runs_header(plan);
  out += '\n';
  for (const RunRecord& r : records) {
    out += std::to_string(r.index) + "," + plan.controllers.at(plan.controller_of(r.case_index)) + "," +
           plan.manoeuvres.at(plan.manoeuvre_of(r.case_index)) + "," +
           plan.disturbances.at(plan.disturbance_of(r.case_index)) + "," + std::to_string(r.sample) + "," +
           std::to_string(r.seed) + "," + (r.complete ? "true" : "false") + ",";
    for (std::size_t k = 0; k < r.failures.size(); ++k) out += (k ? ";" : "") + r.failures[k];
    for (double v : r.metrics) common::append_csv_field(out, common::format_number(v));
    for (double v : r.plant) common::append_csv_field(out, common::format_number(v));
    out += '\n';
  }
  return out;
}

std::string traces_csv(const SweepPlan& plan, std::span<const RunRecord> records) {
  std::string out(kTracesMagic);
  out += '\n';
  out += traces_header(plan);
  out += '\n';
  const std::size_t width = trace_width(plan);
  for (const RunRecord& r : records) {
    append_trace(out, r.index, "depth_m", r.depth, width);
    append_trace(out, r.index, "pitch_rad", r.pitch, width);
  }
  return out;
}

std::vector<RunRecord> read_records(const SweepPlan& plan, const std::filesystem::path& runs_path,
                                    const std::filesystem::path& traces_path) {
  const RecordFile runs(runs_path, kRunsMagic);
  const std::size_t metrics = run_metric_names().size();
  const std::size_t columns = 8 + metrics + plan.perturbed.size();
  if (runs.lines().empty() || runs.lines().front().text != runs_header(plan))
    runs.fail(runs.lines().empty() ? 1 : runs.lines().front().number,
              "expected the header \"" + runs_header(plan) + "\" (the columns of this sweep's plan.toml)");

  std::vector<RunRecord> records;
  std::map<std::int64_t, std::size_t> by_index;
  for (std::size_t i = 1; i < runs.lines().size(); ++i) {
    const Line& line = runs.lines()[i];
    const auto f = split(line.text, ',');
    if (f.size() != columns)
      runs.fail(line.number,
                "expected " + std::to_string(columns) + " fields, got " + std::to_string(f.size()));
    RunRecord r;
    if (!parse_integer(f[0], r.index) || r.index < 0 || r.index >= plan.run_count())
      runs.fail(line.number, "expected a run index in [0, " + std::to_string(plan.run_count()) + ")");
    r.case_index = static_cast<std::size_t>(r.index / plan.samples);
    r.sample = r.index % plan.samples;
    const bool names_match = find_index(plan.controllers, f[1]) == plan.controller_of(r.case_index) &&
                             find_index(plan.manoeuvres, f[2]) == plan.manoeuvre_of(r.case_index) &&
                             find_index(plan.disturbances, f[3]) == plan.disturbance_of(r.case_index);
    std::int64_t sample = -1;
    if (!names_match || !parse_integer(f[4], sample) || sample != r.sample)
      runs.fail(line.number, "run " + std::to_string(r.index) + " should be sample " +
                                 std::to_string(r.sample) + " of case " + plan.case_id(r.case_index));
    if (!parse_integer(f[5], r.seed) || r.seed != sample_seed(plan.seed, r.sample))
      runs.fail(line.number,
                "run " + std::to_string(r.index) + ": the seed is not the plan's seed for its sample");
    if (f[6] != "true" && f[6] != "false") runs.fail(line.number, "expected complete = true or false");
    r.complete = f[6] == "true";
    if (!f[7].empty()) {
      for (std::string_view kind : split(f[7], ';')) {
        const auto& kinds = failure_kind_names();
        if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
          runs.fail(line.number, "unknown failure kind \"" + std::string(kind) + "\"");
        r.failures.emplace_back(kind);
      }
    }
    for (std::size_t k = 8; k < f.size(); ++k) {
      const auto v = common::parse_number(f[k]);
      if (!v)
        runs.fail(line.number, "expected a number in field " + std::to_string(k + 1) + ", got \"" +
                                   std::string(f[k]) + "\"");
      (k < 8 + metrics ? r.metrics : r.plant).push_back(*v);
    }
    if (!by_index.emplace(r.index, records.size()).second)
      runs.fail(line.number, "run " + std::to_string(r.index) + " appears twice");
    records.push_back(std::move(r));
  }

  const RecordFile traces(traces_path, kTracesMagic);
  if (traces.lines().empty() || traces.lines().front().text != traces_header(plan))
    traces.fail(traces.lines().empty() ? 1 : traces.lines().front().number,
                "expected the header \"index,quantity,v0,...\" of this sweep's envelope grid");
  const std::size_t width = trace_width(plan);
  std::vector<int> seen(records.size(), 0);
  for (std::size_t i = 1; i < traces.lines().size(); ++i) {
    const Line& line = traces.lines()[i];
    const auto f = split(line.text, ',');
    std::int64_t index = -1;
    if (f.size() != width + 2 || !parse_integer(f[0], index))
      traces.fail(line.number, "expected a run index, a quantity and " + std::to_string(width) + " values");
    const auto it = by_index.find(index);
    if (it == by_index.end())
      traces.fail(line.number, "run " + std::to_string(index) + " is not in " + runs_path.string());
    RunRecord& r = records[it->second];
    const int bit = f[1] == "depth_m" ? 1 : f[1] == "pitch_rad" ? 2 : 0;
    if (bit == 0) traces.fail(line.number, "expected the quantity depth_m or pitch_rad");
    if (seen[it->second] & bit)
      traces.fail(line.number, "a second " + std::string(f[1]) + " row of run " + std::to_string(index));
    seen[it->second] |= bit;
    std::vector<double>& v = bit == 1 ? r.depth : r.pitch;
    const std::size_t points = plan.envelope_times(r.case_index).size();
    for (std::size_t k = 0; k < points; ++k) {
      const auto x = common::parse_number(f[k + 2]);
      if (!x) traces.fail(line.number, "expected a number in field " + std::to_string(k + 3));
      v.push_back(*x);
    }
  }
  for (std::size_t i = 0; i < records.size(); ++i)
    if (seen[i] != 3)
      traces.fail(traces.lines().empty() ? 1 : traces.lines().back().number,
                  "run " + std::to_string(records[i].index) + " lacks its depth_m or pitch_rad row");
  return records;
}

}  // namespace divesim::sweep
