#include "proxnav/io/costmap_render.hpp"

#include <cairo.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "proxnav/common/join.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/io/costmap_config_yaml.hpp"
#include "proxnav/io/csv.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/io/nav2_params.hpp"
#include "proxnav/io/profile_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/simulation/world_spec.hpp"
#include "cairo_scratch.hpp"
#include "social_yaml_util.hpp"

namespace proxnav::io {

using namespace social_yaml;

Rgb cost_colour(std::uint8_t c) {
  if (c == 0) return {255, 255, 255};
  if (c == costmap::kNoInformation) return {150, 150, 150};
  if (c == costmap::kLethalObstacle) return {0, 0, 0};
  if (c == costmap::kInscribedInflatedObstacle) return {40, 110, 220};
  // Ramp over 1..252 through three stops.
  struct Stop { double t; double r, g, b; };
  static constexpr Stop kStops[] = {{0.0, 255, 246, 200}, {0.5, 247, 142, 40}, {1.0, 160, 0, 60}};
  const double t = (c - 1) / 251.0;
  const Stop& a = t <= 0.5 ? kStops[0] : kStops[1];
  const Stop& b = t <= 0.5 ? kStops[1] : kStops[2];
  const double u = (t - a.t) / (b.t - a.t);
  auto mix = [&](double x, double y) { return static_cast<std::uint8_t>(std::lround(x + (y - x) * u)); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

namespace {

void set_rgb(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0); }

/// Text centred on x with its baseline at y, kept inside the map's w x h pixels (a label of a
/// person by the top edge or a side was cut off).
void text_with_halo(cairo_t* cr, double x, double y, const std::string& s, double size, double w, double h) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  constexpr double m = 3.0;  // margin: the halo reaches 1.5 px beyond the glyphs
  const double tx = std::clamp(x - ext.width / 2, m, std::max(m, w - ext.width - m)) - ext.x_bearing;
  y = std::clamp(y, m - ext.y_bearing, std::max(m - ext.y_bearing, h - m - (ext.height + ext.y_bearing)));
  cairo_move_to(cr, tx, y);
  cairo_text_path(cr, s.c_str());
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke(cr);
  cairo_move_to(cr, tx, y);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
  cairo_show_text(cr, s.c_str());
}

constexpr int kLegendHeight = 46;

/// The legend strip below the map at y0: the title, then the colour keys. Draws when `draw`,
/// else only measures; returns the width it needs [px].
double legend_strip(cairo_t* cr, double y0, const std::string& title, bool draw) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  double x = 8;
  auto advance = [&](const char* text) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, text, &e);
    return e.x_advance;
  };
  auto swatch = [&](Rgb c, const char* label) {
    if (draw) {
      set_rgb(cr, c);
      cairo_rectangle(cr, x, y0 + 24, 14, 14);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
      cairo_set_line_width(cr, 1);
      cairo_stroke(cr);
      cairo_move_to(cr, x + 18, y0 + 35);
      cairo_show_text(cr, label);
    }
    x += 18 + advance(label) + 12;
  };
  swatch(cost_colour(0), "free 0");
  // Ramp 1..252.
  if (draw) {
    for (int i = 0; i < 120; ++i) {
      set_rgb(cr, cost_colour(static_cast<std::uint8_t>(1 + i * 251 / 119)));
      cairo_rectangle(cr, x + i, y0 + 24, 1, 14);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, x + 124, y0 + 35);
    cairo_show_text(cr, "graded 1-252");
  }
  x += 124 + advance("graded 1-252") + 12;
  swatch(cost_colour(253), "inscribed 253");
  swatch(cost_colour(254), "lethal 254");
  swatch(cost_colour(255), "unknown 255");
  double width = x - 4;
  if (!title.empty()) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 12);
    if (draw) {
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_move_to(cr, 8, y0 + 15);
      cairo_show_text(cr, title.c_str());
    }
    width = std::max(width, 8 + advance(title.c_str()) + 8);
  }
  return width;
}

/// The legend's width for `title`, measured on a scratch surface.
int legend_width(const std::string& title) {
  return static_cast<int>(std::ceil(on_scratch_surface([&](cairo_t* cr) { return legend_strip(cr, 0, title, false); })));
}

}  // namespace

std::string image_size_error(int cells_x, int cells_y, const RenderOptions& opt) {
  const long long s = std::clamp(opt.scale, 1, 16);
  const long long mw = cells_x * s, mh = cells_y * s;
  const long long w = std::max(mw, opt.legend && mw > 0 ? static_cast<long long>(std::min(legend_width(opt.title), kMaxImageSide)) : 1LL);
  const long long h = mh + (opt.legend ? kLegendHeight : 0);
  if (w > kMaxImageSide || h > kMaxImageSide || mw <= 0 || mh <= 0)
    return "image would be " + std::to_string(w) + " x " + std::to_string(h) + " pixels (limit " +
           std::to_string(kMaxImageSide) + "); lower the scale";
  return "";
}

RgbImage render_costmap(const costmap::Costmap2D& grid, const std::vector<costmap::TrackedPerson>& people,
                        const RenderOptions& opt) {
  if (const std::string why = image_size_error(grid.size_x(), grid.size_y(), opt); !why.empty())
    throw std::invalid_argument(why);
  const int s = std::clamp(opt.scale, 1, 16);
  const int mw = grid.size_x() * s, mh = grid.size_y() * s;
  const int legend_h = opt.legend ? kLegendHeight : 0;
  // The legend (and its title) is never cut: the picture is as wide as it needs.
  const int w = std::max(mw, opt.legend && mw > 0 ? std::min(legend_width(opt.title), kMaxImageSide) : 1);
  const int h = mh + legend_h;
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surf);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // Beside a map narrower than the legend: grey, not the white of free cells.
  cairo_set_source_rgb(cr, 0.80, 0.80, 0.80);
  cairo_paint(cr);
  // Cells: write pixels directly (exact colours, no antialiasing).
  cairo_surface_flush(surf);
  unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  for (int my = 0; my < grid.size_y(); ++my) {
    const int py0 = (grid.size_y() - 1 - my) * s;
    for (int mx = 0; mx < grid.size_x(); ++mx) {
      const Rgb c = cost_colour(grid.cost(mx, my));
      const std::uint32_t v = 0xFF000000u | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
      for (int dy = 0; dy < s; ++dy) {
        auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(py0 + dy) * stride);
        std::fill(row + mx * s, row + mx * s + s, v);
      }
    }
  }
  cairo_surface_mark_dirty(surf);
  const double ppm = s / grid.resolution();  // pixels per metre
  auto to_px = [&](double x, double y) {
    return std::pair<double, double>((x - grid.origin_x()) * ppm, mh - (y - grid.origin_y()) * ppm);
  };
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  const double font = std::clamp(0.32 * ppm, 10.0, 18.0);
  for (const auto& p : people) {
    const auto [cx, cy] = to_px(p.pose.x, p.pose.y);
    const double r = std::max(3.0, p.radius * ppm);
    cairo_new_path(cr);  // no line from the previous text's end point
    cairo_arc(cr, cx, cy, r, 0, 2 * geometry::kPi);
    cairo_set_source_rgb(cr, 0.10, 0.55, 0.25);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, std::max(1.0, 0.04 * ppm));
    cairo_stroke(cr);
    if (p.heading_known) {
      const double L = r + 0.35 * ppm, c = std::cos(p.pose.yaw), sn = -std::sin(p.pose.yaw);
      const double ex = cx + L * c, ey = cy + L * sn;
      cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
      cairo_set_line_width(cr, std::max(1.5, 0.05 * ppm));
      cairo_move_to(cr, cx, cy);
      cairo_line_to(cr, ex, ey);
      cairo_stroke(cr);
      const double hl = std::max(4.0, 0.15 * ppm), ang = 0.45;
      const double bx = -c, by = -sn;  // back along the arrow
      cairo_move_to(cr, ex, ey);
      cairo_line_to(cr, ex + hl * (bx * std::cos(ang) - by * std::sin(ang)),
                    ey + hl * (bx * std::sin(ang) + by * std::cos(ang)));
      cairo_line_to(cr, ex + hl * (bx * std::cos(-ang) - by * std::sin(-ang)),
                    ey + hl * (bx * std::sin(-ang) + by * std::cos(-ang)));
      cairo_close_path(cr);
      cairo_fill(cr);
    } else {
      text_with_halo(cr, cx, cy + font * 0.35, "?", font, mw, mh);
    }
    if (opt.labels) {
      const std::string label = p.activity.empty() ? p.id : p.activity;
      text_with_halo(cr, cx, cy - r - opt.label_offset * ppm, label, font, mw, mh);
    }
  }
  if (opt.robot) {
    const auto [cx, cy] = to_px(opt.robot->x, opt.robot->y);
    const double r = std::max(3.0, opt.robot_radius * ppm);
    cairo_set_source_rgb(cr, 0.1, 0.2, 0.8);
    cairo_set_line_width(cr, std::max(1.5, 0.05 * ppm));
    cairo_new_path(cr);
    cairo_arc(cr, cx, cy, r, 0, 2 * geometry::kPi);
    cairo_stroke(cr);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, cx + r * std::cos(opt.robot->yaw), cy - r * std::sin(opt.robot->yaw));
    cairo_stroke(cr);
    if (opt.labels) text_with_halo(cr, cx, cy + r + font, "robot", font, mw, mh);
  }
  if (opt.legend) {
    const double y0 = mh;
    cairo_set_source_rgb(cr, 0.96, 0.96, 0.96);
    cairo_rectangle(cr, 0, y0, w, legend_h);
    cairo_fill(cr);
    legend_strip(cr, y0, opt.title, true);
  }
  cairo_destroy(cr);
  cairo_surface_flush(surf);
  RgbImage img(w, h);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t v = row[x];
      img.set(x, y, {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
                     static_cast<std::uint8_t>(v)});
    }
  }
  cairo_surface_destroy(surf);
  return img;
}

namespace {

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  std::filesystem::path q(p);
  return q.is_absolute() ? q : base / q;
}

/// The file the config's `key` names, resolved against `base`; a missing file or a directory is
/// reported at the key's value in the config (the loader of the file itself could only name the
/// file it did not find), with the words scenario files use.
std::filesystem::path existing_file(const YAML::Node& n, const std::string& file, const std::filesystem::path& base,
                                    const std::string& key) {
  const std::filesystem::path full = resolve(base, to_string(n, file, key));
  if (const std::string why = unreadable_reason(full); !why.empty())
    fail(n, file, key + (why == "not found" ? ": file not found: " : ": expected a file, found a directory: ") +
                      full.string());
  return full;
}

/// "master|static_layer|...": what `render.layer` and the caller's layer may name.
std::string layer_names(const proxemics::CostmapConfig& config) {
  std::string names = "master";
  for (const auto& l : config.layers) names += "|" + l.name;
  return names;
}

double req_double(const YAML::Node& m, const char* key, const std::string& file, const std::string& ctx) {
  if (!m[key]) fail(m, file, ctx + ": missing '" + key + "'");
  return to_double(m[key], file, ctx + "." + key);
}

}  // namespace

RenderJob load_render_config(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YAML::Node root = parse_text(read_file_limited(path, kMaxTextFileBytes, "render config"), file, "a render config");
  if (!root.IsMap()) fail(root, file, "expected a mapping (map or area, people, costmap, render)");
  const auto base = path.parent_path();
  RenderJob job;
  job.file = file;
  job.inputs.emplace_back(path, "the input file");
  job.catalog = proxemics::ProfileCatalog::builtin();
  std::optional<proxemics::SocialLayer::Params> nav2_social;
  static const char* kKeys[] = {"title", "map", "area", "robot", "people", "profiles", "profiles_file",
                                "nav2_params", "nav2_key", "costmap", "render"};
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(std::begin(kKeys), std::end(kKeys), k) == std::end(kKeys)) {
      fail(kv.first, file, "unknown key '" + k +
                               "' (title|map|area|robot|people|profiles|profiles_file|nav2_params|nav2_key|costmap|render)");
    }
  }
  if (root["title"]) job.title = to_string(root["title"], file, "title");
  if (root["map"] && root["area"]) fail(root["area"], file, "give either 'map' or 'area', not both");
  if (root["map"]) {
    const std::filesystem::path map_yaml = existing_file(root["map"], file, base, "map");
    LoadedMap loaded = load_map_server_file(map_yaml);
    job.map = std::move(loaded.map);
    job.inputs.emplace_back(map_yaml, "the map YAML " + file + " reads");
    job.inputs.emplace_back(loaded.meta.image, "the map image " + file + " reads");
  } else if (const auto a = root["area"]) {
    if (!a.IsMap()) fail(a, file, "area: expected {size: [w, h], origin: [x, y], resolution}");
    double res = 0.05, ox = 0, oy = 0, sw = 0, sh = 0;
    if (a["resolution"]) res = to_double(a["resolution"], file, "area.resolution");
    const auto sz = a["size"];
    if (!sz || !sz.IsSequence() || sz.size() != 2) fail(sz ? sz : a, file, "area.size: expected [width, height] [m]");
    sw = to_double(sz[0], file, "area.size[0]");
    sh = to_double(sz[1], file, "area.size[1]");
    if (const auto o = a["origin"]) {
      if (!o.IsSequence() || o.size() < 2) fail(o, file, "area.origin: expected [x, y] [m]");
      ox = to_double(o[0], file, "area.origin[0]");
      oy = to_double(o[1], file, "area.origin[1]");
    }
    if (res <= 0.0 || sw <= 0.0 || sh <= 0.0) fail(a, file, "area: size and resolution must be > 0");
    if (!(res >= kMinResolution && res <= kMaxResolution))
      fail(a["resolution"], file, "area.resolution: expected a number from 0.001 to 100 [m/cell]");
    const double nx = std::ceil(sw / res - 1e-9), ny = std::ceil(sh / res - 1e-9);
    if (nx > 8000 || ny > 8000) fail(a, file, "area: at most 8000 x 8000 cells");
    job.map = costmap::Costmap2D(static_cast<int>(nx), static_cast<int>(ny), res, ox, oy);
  } else {
    fail(root, file, "missing 'map' (map_server YAML) or 'area' (empty free space)");
  }
  if (const auto r = root["robot"]) {
    if (!r.IsMap()) fail(r, file, "robot: expected {x, y, yaw}");
    for (const auto& kv : r) {
      const std::string k = kv.first.Scalar();
      if (k != "x" && k != "y" && k != "yaw") fail(kv.first, file, "robot: unknown key '" + k + "' (x|y|yaw)");
    }
    job.options.robot = geometry::Pose2D{req_double(r, "x", file, "robot"), req_double(r, "y", file, "robot"),
                                         r["yaw"] ? to_double(r["yaw"], file, "robot.yaw") : 0.0};
    if (const std::string off = off_map_text(job.options.robot->x, job.options.robot->y, job.map); !off.empty())
      fail(r, file, "robot: " + off);
  }
  if (root["nav2_key"] && !root["nav2_params"])
    fail(root["nav2_key"], file, "nav2_key: needs nav2_params (the Nav2 parameters file to read the block from)");
  if (root["nav2_params"]) {
    const std::string key = root["nav2_key"] ? to_string(root["nav2_key"], file, "nav2_key") : "";
    const std::filesystem::path params = existing_file(root["nav2_params"], file, base, "nav2_params");
    const auto n2 = load_nav2_social(params, key);
    job.inputs.emplace_back(params, "the Nav2 parameters file " + file + " reads");
    job.catalog = n2.catalog;
    nav2_social = apply_to(n2);
  }
  if (root["profiles_file"]) {
    const std::filesystem::path profiles = existing_file(root["profiles_file"], file, base, "profiles_file");
    job.catalog = load_profiles(profiles, job.catalog);
    job.inputs.emplace_back(profiles, "the profile file " + file + " reads");
  }
  if (root["profiles"]) job.catalog = parse_profiles(root["profiles"], file, job.catalog);
  job.costmap = parse_costmap_config(root["costmap"], file, "costmap");
  if (nav2_social) {
    // The imported radii fill in what the config's own social layer block leaves out; a radius
    // written there wins, as `profiles:` wins over the imported profiles (it was overwritten).
    const YAML::Node blocks = root["costmap"];
    for (auto& l : job.costmap.layers) {
      if (auto* sp = std::get_if<proxemics::SocialLayer::Params>(&l.params)) {
        const YAML::Node own = blocks && blocks.IsMap() ? blocks[l.name] : YAML::Node();
        const bool map = own && own.IsMap();
        if (!map || !(own["intimate_radius"] || own["intimate_z_radius"])) sp->intimate_radius = nav2_social->intimate_radius;
        if (!map || !(own["personal_radius"] || own["personal_z_radius"])) sp->personal_radius = nav2_social->personal_radius;
        if (sp->personal_radius <= sp->intimate_radius)
          fail(map ? own : root["nav2_params"], file,
               "costmap." + l.name + ": personal radius " + format_double(sp->personal_radius) +
                   " m is not beyond the intimate radius " + format_double(sp->intimate_radius) +
                   " m (one from nav2_params, one from the block)");
      }
    }
  }
  if (const auto ps = root["people"]) {
    if (!ps.IsSequence()) fail(ps, file, "people: expected a list");
    if (ps.size() > 10000) fail(ps, file, "people: at most 10000");
    int i = 0;
    std::set<std::string> ids;
    for (const auto& pn : ps) {
      const std::string ctx = "people[" + std::to_string(i++) + "]";
      if (!pn.IsMap()) fail(pn, file, ctx + ": expected {id, x, y, yaw, activity}");
      costmap::TrackedPerson p;
      for (const auto& kv : pn) {
        const std::string k = kv.first.Scalar();
        if (k != "id" && k != "x" && k != "y" && k != "yaw" && k != "activity" && k != "heading_known" &&
            k != "speed" && k != "radius") {
          fail(kv.first, file, ctx + ": unknown key '" + k + "' (id|x|y|yaw|activity|heading_known|speed|radius)");
        }
      }
      p.id = pn["id"] ? to_string(pn["id"], file, ctx + ".id") : "p" + std::to_string(i);
      p.pose.x = req_double(pn, "x", file, ctx);
      p.pose.y = req_double(pn, "y", file, ctx);
      // Off the drawn grid she is drawn nowhere (swapped x and y, a map's other origin), as the
      // scenarios refuse a person off their map.
      if (const std::string off = off_map_text(p.pose.x, p.pose.y, job.map); !off.empty())
        fail(pn, file, ctx + ": " + off);
      if (pn["yaw"]) p.pose.yaw = geometry::normalize_angle(to_double(pn["yaw"], file, ctx + ".yaw"));
      p.activity = pn["activity"] ? to_string(pn["activity"], file, ctx + ".activity") : "default";
      if (!job.catalog.contains(p.activity)) {
        fail(pn["activity"], file,
             ctx + ".activity: unknown activity '" + p.activity + "' (profiles: " + join(job.catalog.names()) + ")");
      }
      if (!ids.insert(p.id).second)
        fail(pn["id"] ? pn["id"] : pn, file, ctx + ".id: duplicate person id '" + p.id + "'");
      if (pn["heading_known"]) p.heading_known = to_bool(pn["heading_known"], file, ctx + ".heading_known");
      if (pn["radius"]) {
        p.radius = to_double(pn["radius"], file, ctx + ".radius");
        if (!(p.radius > 0.0 && p.radius <= simulation::kMaxBodyRadiusM))
          fail(pn["radius"], file, ctx + ".radius: expected a radius > 0 and <= 5 [m]");
      }
      if (pn["speed"]) {
        const double v = to_double(pn["speed"], file, ctx + ".speed");
        if (!(v >= 0.0 && v <= 10.0))
          fail(pn["speed"], file, ctx + ".speed: expected a speed from 0 to 10 m/s (along yaw), got " + pn["speed"].Scalar());
        p.velocity = {v * std::cos(p.pose.yaw), v * std::sin(p.pose.yaw)};
      }
      job.people.push_back(p);
    }
  }
  if (const auto r = root["render"]) {
    if (!r.IsMap()) fail(r, file, "render: expected {scale, layer, labels, legend}");
    for (const auto& kv : r) {
      const std::string k = kv.first.Scalar();
      if (k == "scale") {
        job.options.scale = to_int(kv.second, file, "render.scale");
        if (job.options.scale < 1 || job.options.scale > 16) fail(kv.second, file, "render.scale: expected 1..16");
      } else if (k == "layer") {
        job.layer = to_string(kv.second, file, "render.layer");
        job.layer_line = line_of(kv.second);
        job.layer_column = col_of(kv.second);  // checked by render_job, when it is the layer drawn
      } else if (k == "labels") job.options.labels = to_bool(kv.second, file, "render.labels");
      else if (k == "legend") job.options.legend = to_bool(kv.second, file, "render.legend");
      else if (k == "label_offset") job.options.label_offset = to_double(kv.second, file, "render.label_offset");
      else fail(kv.first, file, "render: unknown key '" + k + "' (scale|layer|labels|legend|label_offset)");
    }
  }
  job.options.title = job.title;
  return job;
}

RenderResult render_job(const RenderJob& job, const std::string& layer_in) {
  RenderResult res;
  const std::string layer = layer_in.empty() ? job.layer : layer_in;
  // The job's own layer is located at its render.layer; a caller's (the CLI's --layer) names the file.
  const auto why = [&](const std::string& msg) {
    return layer_in.empty() ? std::string(LoadError(job.file, job.layer_line, job.layer_column, "render.layer: " + msg).what())
                            : msg;
  };
  // Before the costmap is built: an 8000 x 8000-cell area at scale 16 took 3 s and 766 MB to
  // be refused (until session 24, with exit 1).
  RenderOptions opt = job.options;
  if (layer != "master") opt.title = (opt.title.empty() ? "" : opt.title + " - ") + "layer " + layer;
  if (const std::string too_big = image_size_error(job.map.size_x(), job.map.size_y(), opt); !too_big.empty()) {
    res.reason = too_big;
    return res;
  }
  auto lc = proxemics::build_costmap(job.costmap, job.map, job.catalog);
  costmap::UpdateInput in;
  in.people = job.people;
  if (job.options.robot) in.robot = *job.options.robot;
  lc->update(in);
  const costmap::Costmap2D* grid = &lc->master();
  if (layer != "master") {
    const costmap::Layer* l = lc->find(layer);
    if (!l) {
      res.reason = why("no layer named '" + layer + "'" + (layer_in.empty() ? "" : " in " + job.file) + " (" +
                       layer_names(job.costmap) + ")");
      return res;
    }
    if (!l->own_grid()) {
      res.reason = why("layer '" + layer + "' keeps no grid of its own (it edits the master in place)");
      return res;
    }
    grid = l->own_grid();
  }
  res.image = render_costmap(*grid, job.people, opt);
  res.grid = *grid;
  res.ok = true;
  return res;
}

}  // namespace proxnav::io
