// PedSim scenario XML import (see pedsim_xml.hpp).
#include "proxnav/io/pedsim_xml.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "proxnav/common/load_error.hpp"
#include "proxnav/common/utf8.hpp"
#include "proxnav/io/map_server.hpp"

namespace proxnav::io {

namespace sim = proxnav::simulation;

namespace {

class XmlReader {
 public:
  XmlReader(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }

  /// 1-based line and column of a byte offset.
  std::pair<int, int> locate(std::ptrdiff_t offset) const {
    if (offset < 0) return {0, 0};
    const auto off = static_cast<std::size_t>(offset);
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), off);
    const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
    return {static_cast<int>(line), static_cast<int>(off - line_starts_[line - 1] + 1)};
  }
  [[noreturn]] void fail_at(std::ptrdiff_t offset, const std::string& msg) const {
    const auto [l, c] = locate(offset);
    throw LoadError(file_, l, c, msg);
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& msg) const {
    // offset_debug() points at the element's name; report the '<' before it.
    const std::ptrdiff_t off = n.offset_debug();
    fail_at(n.type() == pugi::node_element && off > 0 ? off - 1 : off,
            "<" + std::string(n.name()) + ">: " + msg);
  }
  std::string where(const pugi::xml_node& n) const {
    return "line " + std::to_string(locate(n.offset_debug()).first);
  }

  double number(const pugi::xml_node& n, const char* attr, std::optional<double> def = {}) const {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) {
      if (def) return *def;
      fail(n, std::string("missing attribute '") + attr + "'");
    }
    const std::string s = a.value();
    double v = 0.0;
    const char* begin = s.data();
    const char* end = s.data() + s.size();
    while (begin < end && std::isspace(static_cast<unsigned char>(*begin))) ++begin;
    while (end > begin && std::isspace(static_cast<unsigned char>(end[-1]))) --end;
    if (begin < end && *begin == '+') ++begin;
    const auto r = std::from_chars(begin, end, v);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
      fail(n, std::string("attribute '") + attr + "': expected a finite number, got '" + s + "'");
    return v;
  }
  std::string text(const pugi::xml_node& n, const char* attr) const {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a || std::string(a.value()).empty()) fail(n, std::string("missing attribute '") + attr + "'");
    return a.value();
  }

  const std::string& file() const { return file_; }

 private:
  const std::string& text_;
  std::string file_;
  std::vector<std::size_t> line_starts_;
};

/// Reports attributes other than `known` (they would change the scenario if PedSim used them).
void report_unknown_attributes(const XmlReader& r, const pugi::xml_node& n,
                               std::initializer_list<std::string_view> known,
                               std::vector<std::string>& unsupported) {
  for (const auto& a : n.attributes()) {
    if (std::find(known.begin(), known.end(), std::string_view(a.name())) == known.end())
      unsupported.push_back(std::string(n.name()) + " attribute " + a.name() + " (" + r.where(n) + ")");
  }
}

/// What pugixml accepts but XML does not: an attribute given twice on one element (the first
/// would win without a word) and a second root element after the first.
void reject_malformed_structure(const XmlReader& r, const pugi::xml_document& doc) {
  int roots = 0;
  for (const pugi::xml_node& n : doc.children()) {
    if (n.type() != pugi::node_element) continue;
    if (++roots > 1) r.fail(n, "a second root element <" + std::string(n.name()) + "> (an XML file has one root)");
  }
  std::vector<pugi::xml_node> stack{doc.document_element()};
  while (!stack.empty()) {
    const pugi::xml_node n = stack.back();
    stack.pop_back();
    for (auto a = n.first_attribute(); a; a = a.next_attribute())
      for (auto b = a.next_attribute(); b; b = b.next_attribute())
        if (std::string_view(a.name()) == b.name())
          r.fail(n, "attribute '" + std::string(a.name()) + "' given twice on <" + n.name() + ">");
    for (const pugi::xml_node& c : n.children())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
}

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// A PedSim file names no map, so a run rasterises its walls over the walls, the robot start,
/// the people and the waypoints (rasterise_walls). Grown element by element, so the element
/// that takes it past the map size limit is named; before, the run refused the whole file,
/// blaming "the walls". `what` says what `n` added, with its verb ("this obstacle makes"),
/// `expected` which attributes to change.
void check_extent(const XmlReader& r, const pugi::xml_node& n, const WallsMapExtent& extent,
                  const std::string& what, const std::string& expected) {
  if (!extent.fits()) r.fail(n, what + " " + extent.span_error() + "; expected " + expected + " within that");
}

/// `text`, in the encoding pugixml detected (its encoding_auto: a byte-order mark, UTF-16/32
/// without one, or an ISO-8859-1 / latin1 declaration; else UTF-8), as UTF-8. Converted here
/// rather than by pugixml so that the offsets pugixml reports and the lines XmlReader counts are
/// of one text. Throws at the first code unit that is no character, with the line and column it
/// would have had.
std::string to_utf8(const std::string& text, pugi::xml_encoding enc, const std::string& file) {
  std::size_t unit = 0;
  bool big = false;
  switch (enc) {
    case pugi::encoding_utf8: return text;
    case pugi::encoding_latin1: unit = 1; break;
    case pugi::encoding_utf16_le: unit = 2; break;
    case pugi::encoding_utf16_be: unit = 2, big = true; break;
    case pugi::encoding_utf32_le: unit = 4; break;
    case pugi::encoding_utf32_be: unit = 4, big = true; break;
    default: throw LoadError(file, 0, 0, "unsupported text encoding (expected UTF-8, UTF-16, UTF-32 or ISO-8859-1)");
  }
  const char* name = enc == pugi::encoding_latin1 ? "ISO-8859-1" : unit == 2 ? (big ? "UTF-16BE" : "UTF-16LE")
                                                                             : (big ? "UTF-32BE" : "UTF-32LE");
  std::string out;
  out.reserve(text.size() * (unit == 1 ? 2 : 1));
  int line = 1, column = 1;
  auto bad = [&](const std::string& what) {
    throw LoadError(file, line, column, std::string("not ") + name + " text: " + what);
  };
  if (text.size() % unit != 0)
    bad("the file's " + std::to_string(text.size()) + " bytes are no whole number of " + std::to_string(unit) +
        "-byte code units");
  auto read = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t j = 0; j < unit; ++j) {
      const auto b = static_cast<std::uint8_t>(text[at + (big ? j : unit - 1 - j)]);
      v = (v << 8) | b;
    }
    return v;
  };
  for (std::size_t at = 0; at < text.size(); at += unit) {
    std::uint32_t cp = read(at);
    if (unit == 2 && cp >= 0xd800 && cp <= 0xdbff) {
      const std::uint32_t lo = at + 2 < text.size() ? read(at + 2) : 0;
      if (lo < 0xdc00 || lo > 0xdfff) bad("a high surrogate without its low half");
      cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
      at += 2;
    } else if (cp >= 0xd800 && cp <= 0xdfff) {
      bad("a lone surrogate");
    } else if (cp > 0x10ffff) {
      bad("a code point above U+10FFFF");
    }
    const std::size_t before = out.size();
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xc0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3f)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xe0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3f)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3f)));
    } else {
      out.push_back(static_cast<char>(0xf0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3f)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3f)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3f)));
    }
    if (cp == '\n') {
      ++line;
      column = 1;
    } else {
      column += static_cast<int>(out.size() - before);
    }
  }
  return out;
}

}  // namespace

Scenario parse_pedsim_xml(const std::string& text, const std::string& file, std::uint64_t seed) {
  // pugixml detects the encoding (encoding_auto); a file in another than UTF-8 is converted
  // here and parsed again, so the text in memory, and every offset, is UTF-8.
  pugi::xml_document doc;
  pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  std::string converted;
  const bool convert = res.encoding != pugi::encoding_utf8;
  if (convert) {
    converted = to_utf8(text, res.encoding, file);
    res = doc.load_buffer(converted.data(), converted.size(), pugi::parse_default, pugi::encoding_utf8);
  }
  const std::string& utf8 = convert ? converted : text;
  XmlReader r(utf8, file);
  // Ids and names end up in the JSON outputs, which must be UTF-8 (nlohmann threw "incomplete
  // UTF-8 string" after the run); so must every byte of a file read as UTF-8.
  if (const std::size_t bad = first_invalid_utf8(utf8); bad != std::string::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(utf8[bad]));
    r.fail_at(static_cast<std::ptrdiff_t>(bad),
              std::string("byte ") + hex + " is not UTF-8 (a file without a byte-order mark or an encoding=\"ISO-8859-1\" "
                                           "declaration is read as UTF-8)");
  }
  if (!res) r.fail_at(res.offset, std::string("malformed XML: ") + res.description());
  reject_malformed_structure(r, doc);
  const pugi::xml_node root = doc.document_element();
  // pedsim_ros's ScenarioReader takes <welcome> for <scenario> (its older name).
  if (std::string(root.name()) != "scenario" && std::string(root.name()) != "welcome")
    r.fail(root, "expected the root element <scenario> (or <welcome>)");
  // ScenarioReader is a stream reader: it handles every start element wherever it is nested, in
  // document order, and passes over the ones it does not know. So an <obstacle> inside a
  // <group> is a wall (it was dropped here, with only the group reported). An agent's own
  // children are its route, read with it.
  std::vector<pugi::xml_node> elements;
  {
    std::vector<pugi::xml_node> stack;  // next siblings to visit, innermost last
    for (pugi::xml_node c = root.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      stack.push_back(c);
      break;
    }
    while (!stack.empty()) {
      const pugi::xml_node n = stack.back();
      stack.pop_back();
      for (pugi::xml_node next = n.next_sibling(); next; next = next.next_sibling()) {
        if (next.type() != pugi::node_element) continue;
        stack.push_back(next);
        break;
      }
      elements.push_back(n);
      const std::string tag = n.name();
      if (tag == "agent" || tag == "obstacle" || tag == "waypoint") continue;
      for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
        if (c.type() != pugi::node_element) continue;
        stack.push_back(c);
        break;
      }
    }
  }

  Scenario s;
  s.source = file;
  s.name = std::filesystem::path(file).stem().string();
  std::map<std::string, sim::Waypoint> waypoints;  // defined so far
  std::mt19937_64 rng(seed);
  long total_agents = 0;
  double route_entries = 0.0;  // waypoint ids copied into people's routes
  int person_no = 0;
  bool robot_seen = false;
  WallsMapExtent extent;

  for (const pugi::xml_node& n : elements) {
    const std::string tag = n.name();
    if (tag == "obstacle") {
      report_unknown_attributes(r, n, {"x1", "y1", "x2", "y2"}, s.unsupported);
      if (s.world.walls.size() >= kMaxScenarioWalls) r.fail(n, "too many obstacles");
      s.world.walls.push_back({{r.number(n, "x1"), r.number(n, "y1")},
                               {r.number(n, "x2"), r.number(n, "y2")}});
      extent.grow(s.world.walls.back().a.x(), s.world.walls.back().a.y());
      extent.grow(s.world.walls.back().b.x(), s.world.walls.back().b.y());
      check_extent(r, n, extent, "this obstacle makes", "x1, y1, x2, y2");
    } else if (tag == "waypoint") {
      report_unknown_attributes(r, n, {"id", "x", "y", "r", "b"}, s.unsupported);
      sim::Waypoint w;
      w.id = r.text(n, "id");
      if (waypoints.count(w.id)) r.fail(n, "duplicate waypoint id '" + w.id + "'");
      if (waypoints.size() >= kMaxScenarioWaypoints) r.fail(n, "too many waypoints");
      w.x = r.number(n, "x");
      w.y = r.number(n, "y");
      w.radius_m = r.number(n, "r", 0.5);
      if (w.radius_m <= 0.0) r.fail(n, "attribute 'r': expected a number > 0");
      const double b = r.number(n, "b", 0.0);
      if (b != 0.0)
        s.unsupported.push_back("waypoint " + w.id + " behaviour b=" + n.attribute("b").value());
      waypoints.emplace(w.id, w);
      s.world.waypoints.push_back(w);
      extent.grow(w.x, w.y);
      check_extent(r, n, extent, "this waypoint makes", "x, y");
    } else if (tag == "agent") {
      report_unknown_attributes(r, n, {"x", "y", "n", "dx", "dy", "type"}, s.unsupported);
      const double x = r.number(n, "x"), y = r.number(n, "y");
      const double count = r.number(n, "n", 1.0);
      if (count < 0.0 || count != std::floor(count)) r.fail(n, "attribute 'n': expected an integer >= 0");
      const double dx = r.number(n, "dx", 0.0), dy = r.number(n, "dy", 0.0);
      if (dx < 0.0 || dy < 0.0) r.fail(n, "attributes 'dx', 'dy': expected numbers >= 0");
      const double type = r.number(n, "type", 0.0);
      if (type != 0.0 && type != 1.0 && type != 2.0 && type != 3.0)
        r.fail(n, "attribute 'type': expected 0 (adult), 1 (child), 2 (robot) or 3 (elder)");
      if (total_agents + static_cast<long>(std::min(count, 1e9)) > kMaxPedsimAgents)
        r.fail(n, "too many agents (at most " + std::to_string(kMaxPedsimAgents) + ")");
      total_agents += static_cast<long>(count);

      sim::Route route;
      route.cycle = true;
      for (const pugi::xml_node& c : n.children()) {
        if (c.type() != pugi::node_element) continue;
        const std::string ctag = c.name();
        if (ctag == "addwaypoint") {
          report_unknown_attributes(r, c, {"id"}, s.unsupported);
          const std::string id = r.text(c, "id");
          if (!waypoints.count(id))
            r.fail(c, "waypoint '" + id + "' is not defined before this agent");
          if (route.waypoints.size() >= kMaxScenarioListItems) r.fail(c, "route too long");
          route.waypoints.push_back(id);
        } else {
          std::string what = ctag;
          if (c.attribute("id")) what += std::string(" ") + c.attribute("id").value();
          s.unsupported.push_back("agent " + what + " (" + r.where(c) + ")");
        }
      }

      route_entries += count * static_cast<double>(route.waypoints.size());
      if (route_entries > kMaxPedsimRouteEntries)
        r.fail(n, "routes too long in all (agents x waypoints above " +
                      std::to_string(static_cast<long>(kMaxPedsimRouteEntries)) + ")");

      if (type == 2.0) {
        if (count == 0.0) {
          s.unsupported.push_back("robot agent with n=\"0\" (" + r.where(n) + "): no robot start");
        } else if (robot_seen || count != 1.0) {
          s.unsupported.push_back("extra robot agent (" + r.where(n) + "): only the first robot start is used");
        }
        if (!robot_seen && count >= 1.0) {
          s.world.robot.start = {x, y, 0.0};
          if (!route.waypoints.empty()) {
            const auto& w = waypoints.at(route.waypoints.front());
            s.world.robot.start.yaw = std::atan2(w.y - y, w.x - x);
            s.unsupported.push_back("robot route (" + r.where(n) + "): the robot is driven by the navigator");
          }
          s.world.robot.start_given = true;
          robot_seen = true;
          // Located for check_robot_start (a start on a wall segment or a person), at the '<'.
          const std::ptrdiff_t off = n.offset_debug();
          const auto [line, column] = r.locate(off > 0 ? off - 1 : off);
          Scenario::PlaceMention at;
          at.x = x;
          at.y = y;
          at.line = line;
          at.column = column;
          at.key_path = "<agent type=\"2\">";
          at.robot_start = true;
          s.place_mentions.push_back(at);
          extent.grow(x, y);
          check_extent(r, n, extent, "this robot start makes", "x, y");
        }
        continue;
      }
      const sim::PersonType ptype = type == 1.0 ? sim::PersonType::kChild
                                    : type == 3.0 ? sim::PersonType::kElder
                                                  : sim::PersonType::kAdult;
      for (long k = 0; k < static_cast<long>(count); ++k) {
        sim::PersonSpec p;
        p.id = std::string("p").append(std::to_string(++person_no));  // GCC 12: a false -Wrestrict for "p" + ...
        p.type = ptype;
        p.pose.x = x + (uniform01(rng) - 0.5) * dx;
        p.pose.y = y + (uniform01(rng) - 0.5) * dy;
        if (!route.waypoints.empty()) {
          const auto& w = waypoints.at(route.waypoints.front());
          p.pose.yaw = std::atan2(w.y - p.pose.y, w.x - p.pose.x);
          p.behaviour.kind = sim::BehaviourKind::kWalking;
          p.behaviour.route = route;
        }
        extent.grow(p.pose.x, p.pose.y);
        s.world.people.push_back(std::move(p));
      }
      if (count >= 1.0) {
        std::ostringstream what;
        what << "its people, spread over dx x dy = " << dx << " x " << dy << " m, make";
        check_extent(r, n, extent, what.str(), "x, y, dx, dy");
      }
    } else if (n.parent() == root) {  // one inside it is part of the one listed
      std::string what = tag;
      if (n.attribute("id")) what += std::string(" ") + n.attribute("id").value();
      else if (n.attribute("name")) what += std::string(" ") + n.attribute("name").value();
      else what += " (" + r.where(n) + ")";
      s.unsupported.push_back(what);
    }
  }
  if (const std::string err = simulation::validate(s.world); !err.empty())
    throw LoadError(file, 0, 0, "invalid scenario: " + err);
  return s;
}

}  // namespace proxnav::io
