// `proxnav render CONFIG.yaml --out FILE.png [--layer NAME|master] [--scale N]`: renders the
// costmap a render config describes (map or empty area, people, costmap layers, profiles).
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>

#include "command_registry.hpp"
#include "input_outputs.hpp"
#include "number_options.hpp"
#include "path_options.hpp"
#include "proxnav/io/costmap_csv.hpp"
#include "proxnav/io/costmap_render.hpp"

namespace proxnav::cli {
namespace {

struct RenderOptionsCli {
  std::string config;
  std::string out;
  std::string costs;
  std::string layer;
  int scale = 0;
  bool no_legend = false;
};

void register_render(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<RenderOptionsCli>();
  auto* sub = app.add_subcommand("render", "Render a costmap with people and their zones to PNG");
  sub->add_option("config", o->config, "render config YAML")->required();
  sub->add_option("--out", o->out, "PNG file to write")->required()->check(kNonEmptyPath);
  sub->add_option("--costs", o->costs, "also write the drawn grid's cell costs as CSV (mx,my,x_m,y_m,cost)")
      ->check(kNonEmptyPath);
  sub->add_option("--layer", o->layer, "master (default) or a layer name, e.g. social_layer");
  sub->add_option("--scale", o->scale, "pixels per cell (overrides the config)")->check(whole_number(1, 16));
  sub->add_flag("--no-legend", o->no_legend, "omit the legend strip");
  sub->callback([o, &ctx] {
    io::RenderJob job = io::load_render_config(o->config);
    // --costs may be neither an input nor the --out file.
    auto costs_not_to = job.inputs;
    costs_not_to.emplace_back(o->out, "the --out file");
    for (const auto& [flag, path, not_to] : {std::tuple{"--out", o->out, &job.inputs}, {"--costs", o->costs, &costs_not_to}}) {
      if (path.empty()) continue;
      if (const auto what = overwritten_input(path, *not_to)) {
        std::cerr << "error: " << flag << " " << path << " is " << *what << "\n";
        ctx.exit_code = kExitInputError;
        return;
      }
    }
    if (o->scale > 0) job.options.scale = o->scale;
    if (o->no_legend) job.options.legend = false;
    const auto r = io::render_job(job, o->layer);
    if (!r.ok) {
      std::cerr << "error: " << (o->layer.empty() ? "" : "--layer: ") << r.reason << "\n";
      ctx.exit_code = kExitInputError;
      return;
    }
    io::write_png(r.image, o->out);
    std::cout << "wrote " << o->out << " (" << r.image.width << " x " << r.image.height << " px, layer "
              << (o->layer.empty() ? job.layer : o->layer) << ", " << job.people.size() << " people)\n";
    if (!o->costs.empty()) {
      const io::CsvWriter csv = io::costmap_csv(r.grid);
      csv.write(o->costs);
      std::cout << "wrote " << o->costs << " (" << csv.rows() << " cells)\n";
    }
  });
}
const RegisterCommand kReg(&register_render);
}  // namespace
}  // namespace proxnav::cli
