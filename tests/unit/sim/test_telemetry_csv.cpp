// telemetry.csv: self-describing header, exact round trip, and located errors on reading.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <sstream>

#include "common/input_error.hpp"
#include "telemetry/telemetry_csv.hpp"
#include "unit/sim/sim_test_support.hpp"

namespace divesim::sim {
namespace {

telemetry::Telemetry example() {
  telemetry::Telemetry t;
  t.scenario = "round_trip";
  t.controller = "mrac_mit";
  t.gains = {{"gamma", 0.5}, {"omega_m", 0.2}};
  t.signal_names = {"theta_m[rad]", "vartheta1[-]"};
  for (int k = 0; k < 5; ++k) {
    telemetry::Sample s;
    s.t = 0.1 * k;
    s.x = 0.5 * s.t;
    s.z = 20.0 + 1e-17 * k;  // below a %.15g print: only exact formatting keeps it
    s.pitch = -0.1 / 3.0 * k;
    s.u = 0.5;
    s.stern_cmd = 0.7;
    s.stern = 0.43633231299858238;
    s.thrust_cmd = s.thrust = 8.85;
    s.depth_ref = k < 2 ? std::nan("") : 30.0;
    s.pitch_cmd = std::nan("");
    s.speed_ref = 0.5;
    s.signals = {1.0 / 7.0 * k, -2.5e-300};
    t.samples.push_back(s);
  }
  t.complete = false;
  t.stop_reason = "non-finite state at t = 0.405 s";
  return t;
}

std::string to_text(const telemetry::Telemetry& t) {
  std::ostringstream out;
  telemetry::write_telemetry_csv(t, out);
  return out.str();
}

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

TEST(TelemetryCsv, HeaderNamesEveryColumnWithItsUnit) {
  const std::string text = to_text(example());
  const std::string header =
      "t_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,u_m_s,v_m_s,w_m_s,p_rad_s,q_rad_s,r_rad_s,stern_cmd_rad,"
      "stern_rad,"
      "rudder_cmd_rad,rudder_rad,thrust_cmd_N,thrust_N,depth_ref_m,pitch_cmd_rad,speed_ref_m_s,theta_m[rad],"
      "vartheta1[-]\n";
  EXPECT_NE(text.find("\n" + header), std::string::npos) << text;
  EXPECT_EQ(text.rfind("# divesim telemetry 1\n# scenario: round_trip\n# controller: mrac_mit\n", 0), 0u)
      << text;
  EXPECT_NE(text.find("# gain gamma: 0.5\n"), std::string::npos);
  EXPECT_NE(text.find("# complete: false\n# stop_reason: non-finite state at t = 0.405 s\n"),
            std::string::npos);
}

TEST(TelemetryCsv, RoundTripIsExact) {
  const telemetry::Telemetry in = example();
  const std::string text = to_text(in);
  const telemetry::Telemetry out = telemetry::parse_telemetry_csv(text, "t.csv");
  EXPECT_EQ(out.scenario, in.scenario);
  EXPECT_EQ(out.controller, in.controller);
  EXPECT_EQ(out.gains, in.gains);
  EXPECT_EQ(out.signal_names, in.signal_names);
  EXPECT_EQ(out.complete, in.complete);
  EXPECT_EQ(out.stop_reason, in.stop_reason);
  ASSERT_EQ(out.samples.size(), in.samples.size());
  for (std::size_t i = 0; i < in.samples.size(); ++i) {
    const telemetry::Sample &a = in.samples[i], &b = out.samples[i];
    for (double telemetry::Sample::*m :
         {&telemetry::Sample::t,          &telemetry::Sample::x,         &telemetry::Sample::y,
          &telemetry::Sample::z,          &telemetry::Sample::roll,      &telemetry::Sample::pitch,
          &telemetry::Sample::yaw,        &telemetry::Sample::u,         &telemetry::Sample::v,
          &telemetry::Sample::w,          &telemetry::Sample::p,         &telemetry::Sample::q,
          &telemetry::Sample::r,          &telemetry::Sample::stern_cmd, &telemetry::Sample::stern,
          &telemetry::Sample::rudder_cmd, &telemetry::Sample::rudder,    &telemetry::Sample::thrust_cmd,
          &telemetry::Sample::thrust,     &telemetry::Sample::depth_ref, &telemetry::Sample::pitch_cmd,
          &telemetry::Sample::speed_ref}) {
      EXPECT_TRUE(same(a.*m, b.*m)) << "row " << i;
    }
    ASSERT_EQ(b.signals.size(), a.signals.size());
    for (std::size_t k = 0; k < a.signals.size(); ++k) EXPECT_TRUE(same(a.signals[k], b.signals[k]));
  }
  // Written again, byte for byte the same file.
  EXPECT_EQ(to_text(out), text);
}

TEST(TelemetryCsv, ALongRunIsWrittenInOrderWhateverThreadFormatsIt) {
  // A run of many rows is formatted in two halves (the second on another thread); its file must be
  // the header followed by every row in order, each as a one-row file writes it.
  const telemetry::Telemetry one_row = [] {
    telemetry::Telemetry t = example();
    t.samples.resize(1);
    return t;
  }();
  const std::string header = to_text([&] {
    telemetry::Telemetry t = one_row;
    t.samples.clear();
    return t;
  }());
  telemetry::Telemetry t = one_row;
  t.samples.clear();
  std::string expected = header;
  for (int k = 0; k < 5001; ++k) {
    telemetry::Sample s = example().samples[static_cast<std::size_t>(k % 5)];
    s.t = 0.1 * k;
    s.x = std::sqrt(static_cast<double>(k));
    t.samples.push_back(s);
    telemetry::Telemetry single = one_row;
    single.samples = {s};
    expected += to_text(single).substr(header.size());
  }
  EXPECT_EQ(to_text(t), expected);
}

TEST(TelemetryCsv, AValueThatRepeatsItsColumnIsWrittenByItsOwnBits) {
  // The writer copies the previous row's text when a column repeats its value bit for bit: +0 and
  // -0 (equal, but spelt differently) and the NaNs must still be written each as itself.
  telemetry::Telemetry t = example();
  const double ys[] = {0.0, -0.0, -0.0, 0.0, 0.0};
  const double thrusts[] = {1.5, 1.5, std::nan(""), -std::nan(""), 1.5};
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    t.samples[k].y = ys[k];
    t.samples[k].thrust = thrusts[k];
  }
  const std::string text = to_text(t);
  const telemetry::Telemetry back = telemetry::parse_telemetry_csv(text, "t.csv");
  ASSERT_EQ(back.samples.size(), t.samples.size());
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.samples[k].y), std::bit_cast<std::uint64_t>(ys[k]))
        << "row " << k;
    EXPECT_TRUE(same(back.samples[k].thrust, thrusts[k])) << "row " << k;
  }
  EXPECT_NE(text.find("\n0.4,0.2,0,"), std::string::npos) << text;  // row 4 after the -0 rows
  EXPECT_NE(text.find("\n0.1,0.05,-0,"), std::string::npos) << text;
}

TEST(TelemetryCsv, WriterRefusesAmbiguousNames) {
  telemetry::Telemetry t = example();
  t.signal_names[0] = "a,b";
  EXPECT_THROW(to_text(t), std::invalid_argument);
  t = example();
  t.signal_names[1] = "z_m";
  EXPECT_THROW(to_text(t), std::invalid_argument);
  t = example();
  t.scenario = "two\nlines";
  EXPECT_THROW(to_text(t), std::invalid_argument);
  t = example();
  t.samples[2].signals.pop_back();
  EXPECT_THROW(to_text(t), std::invalid_argument);
}

// The one error parse_telemetry_csv reports for a text built from the example with one line changed.
std::string error_for(const std::string& from, const std::string& to) {
  std::string text = to_text(example());
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    telemetry::parse_telemetry_csv(text, "t.csv");
  } catch (const common::InputError& e) {
    return e.messages().front();
  }
  ADD_FAILURE() << "no error after replacing " << from;
  return {};
}

TEST(TelemetryCsv, ReaderLocatesBadNumbers) {
  // 7 metadata lines and the header come first: line 11 is the row at t = 0.2 s, x_m its column 5.
  EXPECT_EQ(error_for("\n0.2,0.1,", "\n0.2,0.1x,"),
            "t.csv:11:5: column 'x_m': expected a number, got '0.1x'");
}

TEST(TelemetryCsv, ReaderChecksFieldCountsAndTime) {
  EXPECT_EQ(error_for("\n0.2,0.1,", "\n0.2,"), "t.csv:11:1: expected 24 fields as in the header, got 23");
  EXPECT_EQ(error_for("\n0.30000000000000004,", "\n0.1,"),
            "t.csv:12:1: column 't_s': expected a finite time after the previous row's 0.2 s, got 0.1");
}

TEST(TelemetryCsv, ReaderChecksHeaderAndMetadata) {
  EXPECT_EQ(error_for("pitch_rad,", "theta_rad,"),
            "t.csv:8:26: header column 6: expected 'pitch_rad', got 'theta_rad'");
  EXPECT_EQ(error_for("# divesim telemetry 1", "# something else"),
            "t.csv:1:1: expected the first line \"# divesim telemetry 1\" of a DiveSim telemetry file");
  EXPECT_EQ(error_for("# complete: false", "# complete: maybe"),
            "t.csv:6:13: metadata 'complete': expected true or false, got 'maybe'");
  // Found by fuzz_telemetry: a signal named like a fixed column was read, then refused by the writer.
  const std::string header = to_text(example()).substr(0, to_text(example()).find(",vartheta1[-]\n"));
  const std::string column = std::to_string(header.size() - header.rfind('\n') + 1);
  EXPECT_EQ(
      error_for(",vartheta1[-]\n", ",yaw_rad\n"),
      "t.csv:8:" + column +
          ": header column 24: 'yaw_rad' is one of the fixed columns; a signal needs a name of its own");
  EXPECT_EQ(error_for("# controller:", "# controler:"),
            "t.csv:3:3: unknown metadata key 'controler'; expected scenario, controller, gain <name>, "
            "complete or stop_reason");
}

TEST(TelemetryCsv, FileRoundTripThroughAnAtomicWrite) {
  testing::TempDir dir;
  const telemetry::Telemetry in = example();
  telemetry::write_telemetry_csv(in, dir / "telemetry.csv");
  EXPECT_EQ(testing::read_file(dir / "telemetry.csv"), to_text(in));
  EXPECT_EQ(telemetry::read_telemetry_csv(dir / "telemetry.csv").samples.size(), in.samples.size());
  EXPECT_THROW(telemetry::read_telemetry_csv(dir / "missing.csv"), common::InputError);
}

}  // namespace
}  // namespace divesim::sim
