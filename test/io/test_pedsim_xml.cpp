#include <gtest/gtest.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/pedsim_xml.hpp"
#include "proxnav/simulation/world.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::io;
namespace sim = proxnav::simulation;

namespace {
std::string error_of(const std::string& xml) {
  try {
    parse_pedsim_xml(xml, "t.xml", 1);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(PedsimXml, SmallFileCountsPositionsRoutesUnsupported) {
  const auto path = proxnav::testing::source_dir() / "test/data/scenarios/small.xml";
  const Scenario s = load_scenario(path, 7);
  EXPECT_EQ(s.world.walls.size(), 4u);
  EXPECT_DOUBLE_EQ(s.world.walls[1].a.x(), 5.0);
  EXPECT_DOUBLE_EQ(s.world.walls[1].b.y(), 5.0);
  ASSERT_EQ(s.world.waypoints.size(), 2u);
  EXPECT_EQ(s.world.waypoints[1].id, "east");
  EXPECT_DOUBLE_EQ(s.world.waypoints[1].x, 3.0);
  EXPECT_DOUBLE_EQ(s.world.waypoints[1].radius_m, 0.5);
  ASSERT_EQ(s.world.people.size(), 7u);  // 4 adults + 2 children + 1 elder; the robot is not a person
  for (int i = 0; i < 4; ++i) {
    const auto& p = s.world.people[i];
    EXPECT_EQ(p.id, std::string("p") + std::to_string(i + 1));
    EXPECT_EQ(p.type, sim::PersonType::kAdult);
    EXPECT_GE(p.pose.x, -4.0);
    EXPECT_LE(p.pose.x, -2.0);
    EXPECT_GE(p.pose.y, 1.5);
    EXPECT_LE(p.pose.y, 2.5);
    EXPECT_EQ(p.behaviour.kind, sim::BehaviourKind::kWalking);
    EXPECT_EQ(p.behaviour.route.waypoints, (std::vector<std::string>{"east", "west"}));
    EXPECT_TRUE(p.behaviour.route.cycle);
  }
  EXPECT_NE(s.world.people[0].pose.x, s.world.people[1].pose.x);  // spread, not stacked
  EXPECT_EQ(s.world.people[4].type, sim::PersonType::kChild);
  EXPECT_DOUBLE_EQ(s.world.people[4].pose.x, 1.0);  // dx = dy = 0: exactly at (x, y)
  EXPECT_DOUBLE_EQ(s.world.people[4].pose.y, -2.0);
  EXPECT_EQ(s.world.people[4].behaviour.kind, sim::BehaviourKind::kStanding);
  EXPECT_EQ(s.world.people[6].type, sim::PersonType::kElder);
  EXPECT_TRUE(s.world.robot.start_given);
  EXPECT_DOUBLE_EQ(s.world.robot.start.x, 0.0);
  EXPECT_DOUBLE_EQ(s.world.robot.start.y, -4.0);
  EXPECT_EQ(s.unsupported, (std::vector<std::string>{"queue info_desk", "attraction shop"}));

  // Same seed, same spread; another seed, another spread.
  const Scenario again = load_scenario(path, 7);
  const Scenario other = load_scenario(path, 8);
  EXPECT_EQ(again.world.people[2].pose, s.world.people[2].pose);
  EXPECT_NE(other.world.people[2].pose, s.world.people[2].pose);
}

TEST(PedsimXml, WaypointMustComeBeforeTheAgent) {
  const std::string xml =
      "<scenario>\n"
      "  <agent x=\"0\" y=\"0\" n=\"1\" dx=\"0\" dy=\"0\" type=\"0\">\n"
      "    <addwaypoint id=\"w\"/>\n"
      "  </agent>\n"
      "  <waypoint id=\"w\" x=\"1\" y=\"1\" r=\"1\"/>\n"
      "</scenario>\n";
  EXPECT_EQ(error_of(xml), "t.xml:3:5: <addwaypoint>: waypoint 'w' is not defined before this agent");
}

TEST(PedsimXml, MalformedXmlIsLocated) {
  EXPECT_EQ(error_of("<scenario>\n  <obstacle x1=\"0\" y1=\"0\" x2=\"1\" y2=\"1\">\n</scenario>\n"),
            "t.xml:3:3: malformed XML: Start-end tags mismatch");
  EXPECT_EQ(error_of("<scenario>\n  <obstacle x1=\"zero\" y1=\"0\" x2=\"1\" y2=\"1\"/>\n</scenario>"),
            "t.xml:2:3: <obstacle>: attribute 'x1': expected a finite number, got 'zero'");
  EXPECT_EQ(error_of("<scenario>\n<agent x=\"0\" y=\"0\" n=\"2.5\"/></scenario>"),
            "t.xml:2:1: <agent>: attribute 'n': expected an integer >= 0");
  EXPECT_EQ(error_of("<scenario><agent x=\"0\" y=\"0\" n=\"20000\"/></scenario>"),
            "t.xml:1:11: <agent>: too many agents (at most 10000)");
  EXPECT_EQ(error_of("<world/>"), "t.xml:1:1: <world>: expected the root element <scenario> (or <welcome>)");
}

TEST(PedsimXml, SourcesAndUnknownAttributesAreReported) {
  const Scenario s = parse_pedsim_xml(
      "<scenario>\n<source x=\"0\" y=\"0\"/>\n<obstacle x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\" z=\"3\"/>\n"
      "</scenario>",
      "t.xml", 1);
  EXPECT_EQ(s.unsupported,
            (std::vector<std::string>{"source (line 2)", "obstacle attribute z (line 3)"}));
  EXPECT_FALSE(s.world.robot.start_given);
}

// A robot agent with n="0" was called an "extra robot agent: only the first robot start is used"
// while no robot start was used at all; a second robot is extra.
TEST(PedsimXml, RobotAgentsThatGiveNoStartOrASecondOneAreReported) {
  const Scenario none = parse_pedsim_xml(
      "<scenario>\n<agent x=\"-1\" y=\"-3\" n=\"0\" dx=\"0\" dy=\"0\" type=\"2\"/>\n</scenario>", "t.xml", 1);
  EXPECT_EQ(none.unsupported, (std::vector<std::string>{"robot agent with n=\"0\" (line 2): no robot start"}));
  EXPECT_FALSE(none.world.robot.start_given);
  const Scenario two = parse_pedsim_xml(
      "<scenario>\n<agent x=\"-1\" y=\"-3\" n=\"1\" type=\"2\"/>\n<agent x=\"1\" y=\"1\" n=\"1\" type=\"2\"/>\n"
      "</scenario>",
      "t.xml", 1);
  EXPECT_EQ(two.unsupported,
            (std::vector<std::string>{"extra robot agent (line 3): only the first robot start is used"}));
  EXPECT_DOUBLE_EQ(two.world.robot.start.x, -1.0);
}

// A PedSim robot start on an <obstacle> or on an agent is a located error when the scenario
// becomes a run (until session 23 only scenarios with a map were checked).
TEST(PedsimXml, ARobotStartOnAnObstacleIsALocatedError) {
  const Scenario s = parse_pedsim_xml(
      "<scenario>\n<obstacle x1=\"-2\" y1=\"0.1\" x2=\"2\" y2=\"0.1\"/>\n"
      "  <agent x=\"0\" y=\"0\" n=\"1\" dx=\"0\" dy=\"0\" type=\"2\"/>\n</scenario>", "t.xml", 1);
  try {
    (void)mission_from_scenario(s);
    ADD_FAILURE() << "a robot start on an obstacle was assembled into a mission";
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "t.xml:3:3: <agent type=\"2\">: (0, 0) puts the robot (radius 0.22 m) on the wall segment "
                           "(-2, 0.1)..(2, 0.1), 0.100 m from its centre");
  }
  const Scenario agent = parse_pedsim_xml(
      "<scenario>\n<obstacle x1=\"-2\" y1=\"3\" x2=\"2\" y2=\"3\"/>\n"
      "<agent x=\"0\" y=\"0\" n=\"1\" dx=\"0\" dy=\"0\" type=\"2\"/>\n"
      "<agent x=\"0.3\" y=\"0\" n=\"1\" dx=\"0\" dy=\"0\" type=\"0\"/>\n</scenario>", "t.xml", 1);
  EXPECT_THROW((void)mission_from_scenario(agent), LoadError);
}

// pedsim_ros reads <welcome> as <scenario>, and every element wherever it is nested (a stream
// reader): an <obstacle> inside an unknown <group> is a wall, in document order. Until session
// 23 the root was refused and the nested obstacle dropped.
TEST(PedsimXml, WelcomeRootAndNestedElementsAreReadAsPedsimDoes) {
  const Scenario s = parse_pedsim_xml(
      "<welcome>\n<obstacle x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\"/>\n"
      "<group name=\"kitchen\"><obstacle x1=\"0\" y1=\"1\" x2=\"1\" y2=\"1\"/><waypoint id=\"w\" x=\"2\" y=\"2\" r=\"1\"/>"
      "</group>\n<obstacle x1=\"0\" y1=\"2\" x2=\"1\" y2=\"2\"/>\n"
      "<agent x=\"3\" y=\"3\" n=\"1\" dx=\"0\" dy=\"0\" type=\"0\"><addwaypoint id=\"w\"/></agent>\n</welcome>",
      "t.xml", 1);
  ASSERT_EQ(s.world.walls.size(), 3u);
  EXPECT_DOUBLE_EQ(s.world.walls[0].a.y(), 0.0);
  EXPECT_DOUBLE_EQ(s.world.walls[1].a.y(), 1.0);  // the group's, in document order
  EXPECT_DOUBLE_EQ(s.world.walls[2].a.y(), 2.0);
  ASSERT_EQ(s.world.waypoints.size(), 1u);  // defined inside the group, used by the agent after it
  ASSERT_EQ(s.world.people.size(), 1u);
  EXPECT_EQ(s.world.people[0].behaviour.route.waypoints, (std::vector<std::string>{"w"}));
  EXPECT_EQ(s.unsupported, (std::vector<std::string>{"group kitchen"}));
}

TEST(PedsimXml, BundledHouseRuns) {
  const Scenario s = load_scenario(proxnav::testing::source_dir() / "scenarios/pedsim/house.xml", 1);
  EXPECT_EQ(s.world.walls.size(), 12u);
  EXPECT_EQ(s.world.people.size(), 4u);
  EXPECT_EQ(s.unsupported, (std::vector<std::string>{"queue info_desk"}));
  sim::World w(s.world, 1);
  for (int i = 0; i < 200; ++i) w.step(0.05, {});
  EXPECT_TRUE(w.collisions().empty());
  EXPECT_GT(w.person("p1")->pose.x, 1.5);  // the adult is on its way to the kitchen
}

TEST(PedsimXml, RouteCopiesAreBounded) {
  // Fuzzing regression: every agent of an <agent n=...> gets a copy of its route, so a 4 kB file
  // asked for 10000 x 201 route entries (10^9 with a longer route).
  const auto path = proxnav::testing::source_dir() / "test/fuzz/corpus/fuzz_pedsim_xml/regress_route_copies.xml";
  EXPECT_EQ(error_of(proxnav::testing::read_text(path)),
            "t.xml:3:1: <agent>: routes too long in all (agents x waypoints above 2000000)");
}

// A PedSim file names no map: a run rasterises its walls over everything in it. An agent spread
// over 1e9 m made that map too large, and the run refused the file blaming "the walls"; the loader
// names the element that takes the scenario past the limit, with rasterise_walls' arithmetic.
TEST(PedsimXml, AnElementBeyondTheMapSizeLimitIsNamed) {
  const std::string limit =
      " m: more than the map size limit (its walls are rasterised at 0.05 m/cell with a 1 m margin, "
      "at most 20000 cells a side and 100000000 in all: 998 m a side at most); expected ";
  const std::string wall = "<scenario>\n  <obstacle x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/>\n";
  EXPECT_EQ(error_of(wall + "  <agent x=\"1\" y=\"1\" n=\"1\" dx=\"1e9\" dy=\"0\" type=\"0\"/>\n</scenario>\n"),
            "t.xml:3:3: <agent>: its people, spread over dx x dy = 1e+09 x 0 m, make the scenario span 3.66123e+08 x 1" +
                limit + "x, y, dx, dy within that");
  EXPECT_EQ(error_of(wall + "  <obstacle x1=\"0\" y1=\"0\" x2=\"0\" y2=\"998.5\"/>\n</scenario>\n"),
            "t.xml:3:3: <obstacle>: this obstacle makes the scenario span 10 x 998.5" + limit +
                "x1, y1, x2, y2 within that");
  EXPECT_EQ(error_of(wall + "  <waypoint id=\"w\" x=\"-1e6\" y=\"0\"/>\n</scenario>\n"),
            "t.xml:3:3: <waypoint>: this waypoint makes the scenario span 1.00001e+06 x 0" + limit + "x, y within that");
  EXPECT_EQ(error_of(wall + "  <agent x=\"600\" y=\"600\" type=\"2\"/>\n</scenario>\n"),  // 12040 x 12040 cells
            "t.xml:3:3: <agent>: this robot start makes the scenario span 600 x 600" + limit + "x, y within that");

  // At the limit the file loads and its map is rasterised; just past it both refuse.
  const Scenario s = parse_pedsim_xml(wall + "  <obstacle x1=\"0\" y1=\"0\" x2=\"0\" y2=\"998\"/>\n"
                                             "  <agent x=\"5\" y=\"5\" type=\"2\"/>\n</scenario>\n", "t.xml", 1);
  EXPECT_EQ(rasterise_walls(s.world).size_y(), 20001);
  WallsMapExtent extent;
  extent.grow(0.0, 0.0);
  extent.grow(10.0, 998.0);
  ASSERT_TRUE(extent.grid().has_value());
  EXPECT_EQ(extent.grid()->size_x, 241);  // (10 + 2 x 1 m margin) / 0.05 + 1
  EXPECT_EQ(extent.grid()->size_y, 20001);
  EXPECT_DOUBLE_EQ(extent.grid()->origin_x, -1.0);
  EXPECT_TRUE(extent.fits());
  extent.grow(0.0, 998.01);
  EXPECT_FALSE(extent.grid().has_value());
  EXPECT_FALSE(extent.fits());
  EXPECT_TRUE(extent.grid(0.1).has_value());  // coarser cells fit
  sim::WorldSpec past = s.world;
  past.walls.back().b = {0.0, 998.01};
  EXPECT_THROW(rasterise_walls(past), std::invalid_argument);
}

namespace {
/// `ascii` as UTF-16 (little- or big-endian) with a byte-order mark.
std::string utf16(const std::string& ascii, bool big) {
  std::string out = big ? std::string("\xfe\xff", 2) : std::string("\xff\xfe", 2);
  for (const char c : ascii) {
    out.push_back(big ? '\0' : c);
    out.push_back(big ? c : '\0');
  }
  return out;
}
}  // namespace

// pugixml was forced to UTF-8: an ISO-8859-1 declaration was ignored (the id kept byte 0xe9 and
// the JSON outputs threw "incomplete UTF-8 string") and a UTF-16 file was malformed XML.
TEST(PedsimXml, EncodingIsDetectedAndTextIsUtf8) {
  const std::string body = "<scenario>\n  <obstacle x1=\"0\" y1=\"0\" x2=\"8\" y2=\"0\"/>\n"
                           "  <waypoint id=\"caf\xe9\" x=\"1\" y=\"2\" r=\"0.3\"/>\n"
                           "  <agent x=\"1\" y=\"1\" n=\"1\"><addwaypoint id=\"caf\xe9\"/></agent>\n</scenario>\n";
  const Scenario latin1 = parse_pedsim_xml("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + body, "t.xml", 1);
  ASSERT_EQ(latin1.world.waypoints.size(), 1u);
  EXPECT_EQ(latin1.world.waypoints[0].id, "caf\xc3\xa9");
  EXPECT_EQ(latin1.world.people[0].behaviour.route.waypoints, (std::vector<std::string>{"caf\xc3\xa9"}));
  EXPECT_EQ(parse_pedsim_xml("<?xml version=\"1.0\" encoding=\"latin1\"?>\n" + body, "t.xml", 1).world.waypoints[0].id,
            "caf\xc3\xa9");
  // Without the declaration the file is read as UTF-8, and 0xe9 is no UTF-8: located.
  EXPECT_EQ(error_of(body), "t.xml:3:20: byte 0xe9 is not UTF-8 (a file without a byte-order mark or an "
                            "encoding=\"ISO-8859-1\" declaration is read as UTF-8)");
  // UTF-16 with a byte-order mark, either byte order; errors are located in its UTF-8 text.
  const std::string xml16 = "<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n<scenario>\n"
                            "  <waypoint id=\"w1\" x=\"1\" y=\"2\"/>\n</scenario>\n";
  for (const bool big : {false, true}) {
    const Scenario s = parse_pedsim_xml(utf16(xml16, big), "t.xml", 1);
    ASSERT_EQ(s.world.waypoints.size(), 1u);
    EXPECT_EQ(s.world.waypoints[0].id, "w1");
    EXPECT_DOUBLE_EQ(s.world.waypoints[0].y, 2.0);
  }
  EXPECT_EQ(error_of(utf16("<scenario>\n  <waypoint id=\"w1\" x=\"1\" y=\"2\" r=\"-1\"/>\n</scenario>\n", false)),
            "t.xml:2:3: <waypoint>: attribute 'r': expected a number > 0");
  EXPECT_EQ(error_of(utf16("<scenario>\n", false) + std::string("\x00\xd8", 2) + utf16("/>", false).substr(2)),
            "t.xml:2:1: not UTF-16LE text: a high surrogate without its low half");
  EXPECT_EQ(error_of(utf16("<scenario/>", true) + "x"),
            "t.xml:1:1: not UTF-16BE text: the file's 25 bytes are no whole number of 2-byte code units");
}
