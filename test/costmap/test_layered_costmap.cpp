// Layered costmap window semantics: first update is full, later ones only where layers changed,
// cells outside the window keep their values, reset forces a full redraw.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <type_traits>

#include "costmap/paint_layer.hpp"
#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/common/helper_thread.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/static_layer.hpp"

namespace proxnav::costmap {
namespace {

using testing_layers::PaintLayer;

TEST(LayeredCostmap, WindowSemantics) {
  Costmap2D map(10, 10, 1.0, 0.0, 0.0, kFreeSpace);
  map.set_cost(0, 0, kLethalObstacle);
  LayeredCostmap lc(Costmap2D(10, 10, 1.0, 0.0, 0.0));
  lc.add_layer(std::make_unique<StaticLayer>("static", map));
  auto& paint = static_cast<PaintLayer&>(
      lc.add_layer(std::make_unique<PaintLayer>("paint", Costmap2D(10, 10, 1.0, 0.0, 0.0))));
  lc.update({});
  EXPECT_EQ(lc.last_window(), (CellWindow{0, 0, 10, 10}));
  lc.update({});
  EXPECT_TRUE(lc.last_window().empty());

  Costmap2D p(10, 10, 1.0, 0.0, 0.0);
  p.set_cost(5, 6, 77);
  paint.paint(p);
  lc.update({});
  EXPECT_EQ(lc.last_window(), (CellWindow{5, 6, 6, 7}));
  EXPECT_EQ(lc.master().cost(5, 6), 77);
  EXPECT_EQ(lc.master().cost(0, 0), kLethalObstacle);  // outside the window: kept

  paint.paint(Costmap2D(10, 10, 1.0, 0.0, 0.0));
  lc.update({});
  EXPECT_EQ(lc.master().cost(5, 6), 0);  // no stale cost

  lc.reset();
  lc.update({});
  EXPECT_EQ(lc.last_window(), (CellWindow{0, 0, 10, 10}));
  EXPECT_EQ(lc.master().cost(0, 0), kLethalObstacle);
}

TEST(LayeredCostmap, InflationGrowsWindowByRadius) {
  LayeredCostmap lc(Costmap2D(40, 40, 0.1, 0.0, 0.0));
  auto& paint = static_cast<PaintLayer&>(
      lc.add_layer(std::make_unique<PaintLayer>("paint", Costmap2D(40, 40, 0.1, 0.0, 0.0))));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  lc.update({});
  Costmap2D p(40, 40, 0.1, 0.0, 0.0);
  p.set_cost(20, 20, kLethalObstacle);
  paint.paint(p);
  lc.update({});
  // radius 0.55 m = 6 cells (ceil), plus one safety cell each side.
  EXPECT_EQ(lc.find_as<InflationLayer>()->cell_inflation_radius(), 6);
  const CellWindow w = lc.last_window();
  EXPECT_LE(w.min_x, 14);
  EXPECT_GE(w.max_x, 27);
  EXPECT_EQ(lc.master().cost(25, 20), 108);  // d = 0.5 m
}

// A const costmap hands out const layers only (find, find_as and layers() gave mutable ones, so
// a caller holding MissionRunner::costmap() could change a layer's parameters mid-run).
TEST(LayeredCostmap, AConstCostmapGivesConstLayers) {
  LayeredCostmap lc(Costmap2D(10, 10, 0.1, 0.0, 0.0));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  const LayeredCostmap& view = lc;
  static_assert(std::is_same_v<decltype(view.find("inflation")), const Layer*>);
  static_assert(std::is_same_v<decltype(view.find_as<InflationLayer>()), const InflationLayer*>);
  static_assert(std::is_same_v<decltype(*view.layers().begin()), const Layer*>);
  static_assert(std::is_same_v<decltype(lc.find("inflation")), Layer*>);
  static_assert(std::is_same_v<decltype(lc.find_as<InflationLayer>()), InflationLayer*>);
  EXPECT_EQ(view.find("inflation"), lc.find_as<InflationLayer>("inflation"));
  EXPECT_EQ(view.find("static"), nullptr);
  EXPECT_EQ(view.find_as<StaticLayer>(), nullptr);
  int n = 0;
  for (const Layer* l : view.layers()) {
    EXPECT_EQ(l->name(), "inflation");
    ++n;
  }
  EXPECT_EQ(n, 1);
}

// A layer that may run beside the others: it takes the painted grid in update_bounds (its own
// state only) and draws it in prepare(); `fail` makes update_bounds throw.
class SideLayer : public Layer {
 public:
  explicit SideLayer(Costmap2D grid) : Layer("side"), pending_(grid), drawn_(std::move(grid)) {}
  std::string type() const override { return "side"; }
  bool self_contained() const override { return true; }
  void paint(const Costmap2D& g) { pending_ = g; }
  bool fail = false;
  void update_bounds(const UpdateInput&, UpdateRegion& r) override {
    if (fail) throw std::runtime_error("side layer failed");
    testing_layers::add_changed_cells(drawn_, pending_, r);
    todo_ = true;
  }
  void prepare() override {
    if (todo_) drawn_ = pending_;
    todo_ = false;
  }
  void update_costs(Costmap2D& master, const CellWindow& w) override {
    prepare();
    combine(master, drawn_, w, CombineMode::kMax);
  }

 private:
  Costmap2D pending_, drawn_;
  bool todo_ = false;
};

struct SideStack {
  LayeredCostmap lc{Costmap2D(40, 30, 1.0, 0.0, 0.0)};
  PaintLayer* paint = nullptr;
  SideLayer* side = nullptr;
  SideStack() {
    paint = static_cast<PaintLayer*>(
        &lc.add_layer(std::make_unique<PaintLayer>("paint", Costmap2D(40, 30, 1.0, 0.0, 0.0))));
    side = static_cast<SideLayer*>(&lc.add_layer(std::make_unique<SideLayer>(Costmap2D(40, 30, 1.0, 0.0, 0.0))));
    InflationLayer::Params ip;
    ip.inflation_radius = 3.0;
    ip.inscribed_radius = 0.5;
    lc.add_layer(std::make_unique<InflationLayer>("inflation", ip));
  }
};

// The helper runs the side layer's passes; its rectangles join the region at its place (before
// the inflation layer, which grows them), so windows and master are those of one thread.
TEST(LayeredCostmap, AHelperThreadGivesTheSameWindowsAndMaster) {
  common::HelperThread helper;
  SideStack alone, helped;
  helped.lc.set_helper(&helper);
  for (int step = 0; step <= 12; ++step) {
    Costmap2D p(40, 30, 1.0, 0.0, 0.0), q(40, 30, 1.0, 0.0, 0.0);
    p.set_cost((3 * step) % 40, 5, kLethalObstacle);
    q.set_cost(39 - (5 * step) % 40, 20 + step % 7, static_cast<std::uint8_t>(10 + 20 * step));
    if (step % 3 == 0) q.set_cost(7, 27, kLethalObstacle);
    for (SideStack* s : {&alone, &helped}) {
      s->paint->paint(p);
      s->side->paint(q);
      s->lc.update({});
    }
    ASSERT_EQ(alone.lc.last_windows(), helped.lc.last_windows()) << "step " << step;
    ASSERT_EQ(alone.lc.master().data(), helped.lc.master().data()) << "step " << step;
  }
  EXPECT_EQ(helped.lc.master().cost(7, 27), kLethalObstacle);  // drawn by the side layer (step 12)
  EXPECT_EQ(helped.lc.master().cost(7, 26), alone.lc.master().cost(7, 26));
  EXPECT_GT(helped.lc.master().cost(7, 26), kFreeSpace);  // inflated around it
}

// A helper that never gets a core (held) does not hold the update up: this thread withdraws the
// side layer's drawing and does it itself, with the same windows and master as one thread.
TEST(LayeredCostmap, AHelperWithoutACoreDoesNotHoldTheUpdateUp) {
  common::HelperThread helper;
  helper.hold();
  SideStack alone, helped;
  helped.lc.set_helper(&helper);
  for (int step = 0; step <= 6; ++step) {
    Costmap2D q(40, 30, 1.0, 0.0, 0.0);
    q.set_cost(3 + 5 * step, 12, kLethalObstacle);
    for (SideStack* s : {&alone, &helped}) {
      s->side->paint(q);
      s->lc.update({});
    }
    ASSERT_EQ(alone.lc.last_windows(), helped.lc.last_windows()) << "step " << step;
    ASSERT_EQ(alone.lc.master().data(), helped.lc.master().data()) << "step " << step;
  }
  EXPECT_EQ(helped.lc.master().cost(33, 12), kLethalObstacle);  // step 6, drawn on this thread
  EXPECT_EQ(helped.lc.master().cost(28, 12), alone.lc.master().cost(28, 12));
  helper.release();
}

TEST(LayeredCostmap, AHelperThreadsLayerExceptionReachesTheCaller) {
  common::HelperThread helper;
  SideStack s;
  s.lc.set_helper(&helper);
  s.lc.update({});
  s.side->fail = true;
  EXPECT_THROW(s.lc.update({}), std::runtime_error);
  s.side->fail = false;
  Costmap2D q(40, 30, 1.0, 0.0, 0.0);
  q.set_cost(2, 2, 99);
  s.side->paint(q);
  s.lc.update({});  // the helper is free again
  EXPECT_EQ(s.lc.master().cost(2, 2), 99);
}

}  // namespace
}  // namespace proxnav::costmap
