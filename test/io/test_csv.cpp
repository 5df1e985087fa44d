#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/csv.hpp"
#include "proxnav/io/run_metrics_csv.hpp"
#include "proxnav/io/trajectory_csv.hpp"
#include "proxnav/metrics/statistics.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::io;

namespace {
// Expects parse_csv(text) to throw a LoadError at line:col whose message contains `what`.
void expect_error(const std::string& text, int line, int col, const std::string& what) {
  try {
    parse_csv(text, "bad.csv");
    FAIL() << "no error for: " << text;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), col) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.csv:" + std::to_string(line) + ":", 0), 0u);
  }
}
}  // namespace

TEST(Csv, DoublesRoundTripBitExact) {
  std::vector<double> values = {0.0,  -0.0, 0.1, 1.0 / 3.0, 89.28, -1e-300, 5e-324,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
  std::mt19937_64 rng(42);
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t bits = rng();
    const double d = std::bit_cast<double>(bits);
    if (!std::isnan(d)) values.push_back(d);
  }
  CsvWriter w({"v"});
  for (double v : values) w.add_row(CsvRow().add(v));
  const CsvDocument doc = parse_csv(w.text());
  ASSERT_EQ(doc.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(doc.number(i, "v")),
              std::bit_cast<std::uint64_t>(values[i]))
        << doc.text(i, "v");
  }
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(1e21), "1e+21");
  EXPECT_EQ(format_double(std::nan("")), "nan");
  EXPECT_TRUE(std::isnan(parse_csv("v\nnan\n").number(0, "v")));
}

TEST(Csv, QuotingFollowsRfc4180) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");
  EXPECT_EQ(csv_field(""), "");

  CsvWriter w({"id", "note", "n"});
  w.add_row(CsvRow().add("p,1").add("he said \"go\"\r\nthen left").add(3));
  w.add_row(CsvRow().add("p2").empty().add(true));
  EXPECT_EQ(w.text(),
            "id,note,n\n"
            "\"p,1\",\"he said \"\"go\"\"\r\nthen left\",3\n"
            "p2,,true\n");
  EXPECT_EQ(w.rows(), 2u);
  EXPECT_THROW(w.add_row(std::vector<std::string>{"only one"}), std::invalid_argument);

  const CsvDocument doc = parse_csv(w.text(), "w.csv");
  ASSERT_EQ(doc.size(), 2u);
  EXPECT_EQ(doc.text(0, "id"), "p,1");
  EXPECT_EQ(doc.text(0, "note"), "he said \"go\"\r\nthen left");
  EXPECT_EQ(doc.integer(0, "n"), 3);
  EXPECT_EQ(doc.records()[1].line, 4);  // the quoted CRLF made record 1 span lines 2-3
  EXPECT_EQ(doc.text(1, "note"), "");
  EXPECT_FALSE(doc.optional_number(1, "note").has_value());
  EXPECT_TRUE(doc.boolean(1, "n"));
}

TEST(Csv, CrlfBomAndBlankLines) {
  const CsvDocument doc = parse_csv("\xEF\xBB\xBF" "a,b\r\n1,+2.5\r\n\r\n3,4");
  ASSERT_EQ(doc.size(), 2u);
  EXPECT_EQ(doc.header(), (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(doc.number(0, "b"), 2.5);
  EXPECT_EQ(doc.integer(1, "a"), 3);
  EXPECT_EQ(doc.records()[1].line, 4);
}

TEST(Csv, MalformedInputGivesLocatedErrors) {
  expect_error("", 1, 1, "empty CSV");
  expect_error("a,b\n1,2\n3\n", 3, 1, "expected 2 fields, found 1");
  expect_error("a,b\n1,2,3\n", 2, 1, "expected 2 fields, found 3");
  expect_error("a,b\n1,\"open\n2,3\n", 2, 3, "unterminated quoted field");
  expect_error("a,b\n\"x\"y,2\n", 2, 4, "after a closing quote");
  expect_error("a,b\n1,x\"y\n", 2, 4, "quote inside an unquoted field");
  expect_error("a,b\n1,2\r3,4\n", 2, 4, "bare CR");
  expect_error("a,a\n", 1, 3, "duplicate column 'a'");
  expect_error("a,,c\n", 1, 3, "empty column name");
}

TEST(Csv, ConversionErrorsPointAtTheField) {
  const CsvDocument doc = parse_csv("tau_s,ok\n1.5,true\n  2,maybe\n12x,1\n", "it.csv");
  EXPECT_DOUBLE_EQ(doc.number(0, "tau_s"), 1.5);
  try {
    doc.number(1, "tau_s");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "it.csv:3:1: column 'tau_s': expected a number, got '  2'");
  }
  try {
    doc.boolean(1, "ok");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 5);
  }
  EXPECT_THROW(doc.integer(2, "tau_s"), LoadError);
  try {
    doc.number(0, "d_min_m");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "it.csv:1: missing column 'd_min_m'");
  }
}

TEST(Csv, WriteAtomicallyAndReadBack) {
  proxnav::testing::TempDir dir;
  CsvWriter w({"x"});
  w.add_row(CsvRow().add(0.30000000000000004));
  w.write(dir / "out.csv");
  EXPECT_EQ(proxnav::testing::read_text(dir / "out.csv"), "x\n0.30000000000000004\n");
  EXPECT_DOUBLE_EQ(read_csv(dir / "out.csv").number(0, "x"), 0.1 + 0.2);
  try {
    read_csv(dir / "missing.csv");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.csv"), std::string::npos);
  }
}

TEST(TrajectoryCsv, ColumnsAndValues) {
  using geometry::Pose2D;
  metrics::Sample a;
  a.time_s = 0.0;
  a.robot = Pose2D{-1.0, -3.0, 0.0};
  a.velocity = {0.3, 0.0};
  a.people = {metrics::PersonSample{"alice", Pose2D{2.5, -3.0, 1.5}, 0.25}};
  a.ruler_cost = 0;
  metrics::Sample b = a;
  b.time_s = 0.05;
  b.robot.x = -0.985;
  b.ruler_cost = 120;
  b.master_cost = 7;
  b.people.push_back(metrics::PersonSample{"bob, jr", Pose2D{0.0, 5.0, 0.0}, 0.3});
  b.collision = true;
  b.collision_with = "wall";
  const std::vector<metrics::Sample> samples = {a, b};
  const std::vector<metrics::Mark> marks = {{1, "approach"}};
  const std::string csv = trajectory_csv(samples, marks);
  EXPECT_EQ(csv,
            "time_s,robot_x_m,robot_y_m,robot_yaw_rad,robot_v_mps,robot_w_radps,robot_radius_m,"
            "ruler_cost,master_cost,collision,collision_with,segment,nearest_person_id,"
            "nearest_distance_m,alice.x_m,alice.y_m,alice.yaw_rad,\"bob, jr.x_m\","
            "\"bob, jr.y_m\",\"bob, jr.yaw_rad\"\n"
            "0,-1,-3,0,0.3,0,0.22,0,0,false,,,alice,3.5,2.5,-3,1.5,,,\n"
            "0.05,-0.985,-3,0,0.3,0,0.22,120,7,true,wall,approach,alice,3.485,2.5,-3,1.5,0,5,0\n");
  const CsvDocument doc = parse_csv(csv);
  EXPECT_EQ(doc.header().size(), 20u);
  EXPECT_DOUBLE_EQ(doc.number(1, "nearest_distance_m"), 2.5 + 0.985);
  EXPECT_FALSE(doc.optional_number(0, "bob, jr.x_m").has_value());

  proxnav::testing::TempDir dir;
  write_trajectory_csv(dir / "trajectory.csv", samples, marks);
  EXPECT_EQ(proxnav::testing::read_text(dir / "trajectory.csv"), csv);
}

TEST(RunMetricsCsv, RoundTripAndStatisticsFromCsv) {
  // A synthetic iterations.csv: the experiment's own columns, then the metric columns.
  std::vector<std::string> header = {"condition", "iteration"};
  for (const auto& c : run_metrics_csv_columns()) header.push_back(c);
  CsvWriter w(header);
  const double taus[] = {80.1, 90.2, 100.3};
  for (int i = 0; i < 3; ++i) {
    metrics::RunMetrics r;
    r.tau_s = taus[i];
    r.path_length_m = 7.0 + i;
    r.d_min_m = i == 2 ? std::numeric_limits<double>::infinity() : 0.6 + 0.1 * i;
    r.psi_personal_percent = 100.0 / 3.0 * i;
    r.success = i != 1;
    r.failure_reason = i == 1 ? "stuck, no progress" : "";
    r.people_collisions = i;
    r.sample_rate_hz = 1.0;
    CsvRow row;
    row.add("default").add(i);
    append_run_metrics(row, r);
    w.add_row(row);
  }
  const CsvDocument doc = parse_csv(w.text(), "iterations.csv");
  std::vector<metrics::RunMetrics> runs;
  for (std::size_t k = 0; k < doc.size(); ++k) runs.push_back(run_metrics_from_csv(doc, k));
  EXPECT_EQ(runs[1].failure_reason, "stuck, no progress");
  EXPECT_FALSE(runs[1].success);
  EXPECT_TRUE(std::isinf(runs[2].d_min_m));
  EXPECT_EQ(runs[1].psi_personal_percent, 100.0 / 3.0);  // bit-exact through the text
  const metrics::ConditionSummary s = metrics::summarise("default", runs);
  EXPECT_DOUBLE_EQ(s.tau.mean, (80.1 + 90.2 + 100.3) / 3);
  EXPECT_NEAR(s.tau.std, 10.1, 1e-12);
  EXPECT_DOUBLE_EQ(s.d_min.mean, 0.65);
  EXPECT_DOUBLE_EQ(s.success_rate.mean, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.collisions.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.collisions.std, 1.0);
}
