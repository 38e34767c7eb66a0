// Every PLplot call of the project lives in this file: PLplot keeps global state (current
// stream, abort handler), so figures are drawn one at a time under one mutex.

#include "render/plots.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "render/plot_geometry.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

enum Palette : int {
  kBackground = 0,
  kInk,
  kRed,
  kBlue,
  kGreen,
  kOrange,
  kMagenta,
  kCyan,
  kGrey,
  kBrown,
  kObstacleFill,  // an obstacle's cut at the path's depth
  kSand,          // the seabed
  kRoute,         // the route planner's route
  kPaletteSize
};
constexpr int kRunColors[] = {kBlue, kRed, kGreen, kOrange, kMagenta, kCyan, kBrown, kGrey};
constexpr int kFigureWidth = 1000;
constexpr int kFigureHeight = 750;

std::mutex plplot_mutex;
std::string* plplot_abort_message = nullptr;  // guarded by plplot_mutex

void OnPlplotAbort(PLCHAR_VECTOR message) {
  if (plplot_abort_message && plplot_abort_message->empty()) *plplot_abort_message = message;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void Add(const std::vector<double>& values) {
    for (double v : values) Add(v);
  }
  // A valid, slightly padded interval even for empty or constant data (PLplot rejects those).
  Range Padded(double fraction = 0.05, double minimum_half_width = 0.5) const {
    if (!(lo <= hi)) return {-1.0, 1.0};
    const double mid = 0.5 * (lo + hi);
    const double half = std::max(0.5 * (hi - lo) * (1.0 + 2.0 * fraction), minimum_half_width);
    return {mid - half, mid + half};
  }
};

// Draws one figure twice (pngcairo and svgcairo). `draw` runs with PLplot initialised.
std::vector<fs::path> Figure(const fs::path& stem, const std::function<void()>& draw) {
  std::vector<fs::path> written;
  std::lock_guard lock(plplot_mutex);
  for (const auto& [device, extension] :
       {std::pair{"pngcairo", ".png"}, std::pair{"svgcairo", ".svg"}}) {
    fs::path file = stem;
    file += extension;
    std::string abort_message;
    plplot_abort_message = &abort_message;
    PLINT stream = 0;
    plmkstrm(&stream);
    plsabort(OnPlplotAbort);
    plsdev(device);
    plsfnam(file.c_str());
    plspage(0, 0, kFigureWidth, kFigureHeight, 0, 0);
    const int palette[kPaletteSize][3] = {
        {255, 255, 255}, {20, 20, 20},    {214, 39, 40},  {31, 119, 180},  {44, 160, 44},
        {255, 127, 14},  {200, 60, 180},  {23, 190, 207}, {127, 127, 127}, {140, 86, 75},
        {244, 182, 170}, {222, 205, 160}, {230, 159, 0}};
    plscmap0n(kPaletteSize);
    for (int i = 0; i < kPaletteSize; ++i) {
      plscol0(i, palette[i][0], palette[i][1], palette[i][2]);
    }
    plinit();
    plfontld(1);
    try {
      draw();
    } catch (...) {
      plend1();
      plplot_abort_message = nullptr;
      throw;
    }
    plend1();
    plplot_abort_message = nullptr;
    if (!abort_message.empty()) {
      throw std::runtime_error(file.string() + ": PLplot: " + abort_message);
    }
    if (!fs::exists(file) || fs::file_size(file) == 0) {
      throw std::runtime_error(file.string() + ": PLplot wrote nothing");
    }
    written.push_back(file);
  }
  return written;
}

void Line(const std::vector<double>& x, const std::vector<double>& y, int color, int style = 1,
          double width = 2.0) {
  const size_t n = std::min(x.size(), y.size());
  if (n < 1) return;
  plcol0(color);
  pllsty(style);
  plwidth(width);
  plline(static_cast<PLINT>(n), x.data(), y.data());
  pllsty(1);
  plwidth(1.0);
}

void HorizontalLine(double t0, double t1, double y, int color) {
  if (!std::isfinite(y)) return;
  Line({t0, t1}, {y, y}, color, 2, 1.5);
}

void Axes(const Range& x, const Range& y, bool equal_aspect, const char* x_label,
          const char* y_label, const std::string& title) {
  plcol0(kInk);
  plenv(x.lo, x.hi, y.lo, y.hi, equal_aspect ? 1 : 0, 2);
  pllab(x_label, y_label, title.c_str());
}

// The corner of the plot box (x, y ranges; y up) that the fewest of `points` fall in, as
// pllegend position flags, so the legend hides as little as possible; a corner holding one of
// `keep_clear` (the start and goal markers) is taken only when every corner holds one.
PLINT EmptiestCorner(const std::vector<std::pair<double, double>>& points, double x0, double x1,
                     double y0, double y1,
                     const std::vector<std::pair<double, double>>& keep_clear = {}) {
  const PLINT corners[4] = {PL_POSITION_TOP | PL_POSITION_RIGHT, PL_POSITION_TOP | PL_POSITION_LEFT,
                            PL_POSITION_BOTTOM | PL_POSITION_RIGHT,
                            PL_POSITION_BOTTOM | PL_POSITION_LEFT};
  long counts[4] = {0, 0, 0, 0};
  const auto count = [&](double x, double y, long weight) {
    const double fx = (x - x0) / (x1 - x0), fy = (y - y0) / (y1 - y0);
    const bool right = fx > 0.55, left = fx<0.45, top = fy> 0.65, bottom = fy < 0.35;
    counts[0] += weight * (top && right), counts[1] += weight * (top && left);
    counts[2] += weight * (bottom && right), counts[3] += weight * (bottom && left);
  };
  for (const auto& [x, y] : points) count(x, y, 1);
  const long beyond_any_count = static_cast<long>(points.size()) + 1;
  for (const auto& [x, y] : keep_clear) count(x, y, beyond_any_count);
  return corners[std::min_element(counts, counts + 4) - counts];
}

void Legend(const std::vector<std::string>& labels, const std::vector<int>& colors,
            const std::vector<int>& styles, PLINT position = PL_POSITION_TOP | PL_POSITION_RIGHT) {
  const int n = static_cast<int>(labels.size());
  if (n == 0) return;
  std::vector<PLINT> options(n, PL_LEGEND_LINE), line_colors(colors.begin(), colors.end()),
      line_styles(styles.begin(), styles.end()), text_colors(n, kInk);
  std::vector<PLFLT> line_widths(n, 2.0);
  std::vector<const char*> texts;
  for (const std::string& l : labels) texts.push_back(l.c_str());
  PLFLT width = 0, height = 0;
  plcol0(kInk);
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           position | PL_POSITION_INSIDE, 0.01, 0.01, 0.08, kBackground, kInk, 1, 0, 0, n,
           options.data(), 0.8, 0.8, 1.6, 0.0, text_colors.data(), texts.data(), nullptr, nullptr,
           nullptr, nullptr, line_colors.data(), line_styles.data(), line_widths.data(), nullptr,
           nullptr, nullptr, nullptr);
}

std::vector<double> Ellipse(double cx, double cy, double a, double b, bool want_x) {
  std::vector<double> out;
  for (int i = 0; i <= 72; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 72;
    out.push_back(want_x ? cx + a * std::cos(angle) : cy + b * std::sin(angle));
  }
  return out;
}

std::vector<double> Component(const std::vector<Vec3>& points, int k, double sign = 1.0) {
  std::vector<double> out;
  for (const Vec3& p : points) out.push_back(sign * p[k]);
  return out;
}

std::vector<double> Component2(const Polyline2& points, int k) {
  std::vector<double> out;
  for (const Vec2& p : points) out.push_back(p[k]);
  return out;
}

std::vector<Vec3> Positions(const TrajectoryRecord& trajectory) {
  std::vector<Vec3> out;
  for (const VehicleState& s : trajectory.states) out.push_back(s.position);
  return out;
}

// The planner's routes as `draw(index into record.routes, style, width)` calls: the last one
// (in force at the end of the run) solid and wide, the ones it replaced dotted.
void ForEachRoute(const RunRecord& record, const std::function<void(size_t, int, double)>& draw) {
  for (size_t i = 0; i < record.routes.size(); ++i) {
    const bool last = i + 1 == record.routes.size();
    draw(i, last ? 1 : 3, last ? 2.0 : 1.0);
  }
}

// Legend entries for the routes of `records`.
void AddRouteLegend(const std::vector<const RunRecord*>& records, std::vector<std::string>* labels,
                    std::vector<int>* colors, std::vector<int>* styles) {
  bool any = false, replanned = false;
  for (const RunRecord* record : records) {
    any = any || !record->routes.empty();
    replanned = replanned || record->routes.size() > 1;
  }
  if (any) labels->push_back("planned route"), colors->push_back(kRoute), styles->push_back(1);
  if (replanned) {
    labels->push_back("replaced route"), colors->push_back(kRoute), styles->push_back(3);
  }
}

// Where the path passes an obstacle: the row whose x-y position is nearest the obstacle's
// centre at that row's time, the obstacle placed there, and the vehicle's depth.
struct ClosestPass {
  int row = 0;
  PlacedObstacle obstacle;
  double depth = 0.0;
};

ClosestPass FindClosestPass(const World& world, const RunRecord& record, int index) {
  const TrajectoryRecord& trajectory = record.trajectory;
  ClosestPass best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < trajectory.rows(); ++i) {
    const PlacedObstacle placed = PlaceObstacle(world, record, index, trajectory.t[i]);
    const double d =
        (trajectory.states[i].position.head<2>() - placed.position.head<2>()).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = {i, placed, trajectory.states[i].position.z()};
    }
  }
  return best;
}

// The row of the smallest finite clearance, or -1.
int MinClearanceRow(const TrajectoryRecord& trajectory) {
  int row = -1;
  for (int i = 0; i < trajectory.rows(); ++i) {
    if (std::isfinite(trajectory.clearance[i]) &&
        (row < 0 || trajectory.clearance[i] < trajectory.clearance[row])) {
      row = i;
    }
  }
  return row;
}

std::string Meters(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f m", value);
  return text;
}

void Marker(double x, double y, int color, int symbol, double size = 1.6) {
  PLFLT px = x, py = y;
  plcol0(color);
  plschr(0, size);
  plpoin(1, &px, &py, symbol);
  plschr(0, 1.0);
}

void Label(double x, double y, const std::string& text, int color, double justification = 0.0) {
  plcol0(color);
  plschr(0, 0.8);
  plptex(x, y, 1.0, 0.0, justification, text.c_str());
  plschr(0, 1.0);
}

void Fill(const Polyline2& polygon, int color) {
  if (polygon.size() < 3) return;
  std::vector<double> x = Component2(polygon, 0), y = Component2(polygon, 1);
  plcol0(color);
  plfill(static_cast<PLINT>(x.size()), x.data(), y.data());
}

// Obstacles and the goal on an x-y plot. Each obstacle's footprint outline (the shadow of its
// whole body, dashed) is drawn where it stood at the first run's closest pass; its cut at the
// depth the path had there is filled, so the reader sees what the path actually went around;
// when the path passed over or under it, the gap is written instead. A moving obstacle also
// shows its centre track (dotted). Extends `x` and `y` with what it draws when `measure`.
void DrawTopViewExtras(const RunRecord& record, const World& world, Range* x, Range* y,
                       bool measure) {
  const WorldSpec& spec = world.spec;
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const int id = static_cast<int>(i);
    const ClosestPass pass = FindClosestPass(world, record, id);
    const Polyline2 outline = FootprintOutline(pass.obstacle);
    if (measure) {
      x->Add(Component2(outline, 0)), y->Add(Component2(outline, 1));
      if (const auto it = record.obstacle_tracks.find(id); it != record.obstacle_tracks.end()) {
        x->Add(Component(it->second.positions, 0)), y->Add(Component(it->second.positions, 1));
      }
      continue;
    }
    const std::vector<Polyline2> cut = CrossSection(pass.obstacle, pass.depth);
    const bool closed_cut = !std::holds_alternative<MeshSpec>(spec.obstacles[i]);
    for (const Polyline2& piece : cut) {
      if (closed_cut) Fill(piece, kObstacleFill);
      Line(Component2(piece, 0), Component2(piece, 1), kRed, 1, closed_cut ? 1.5 : 2.0);
    }
    Line(Component2(outline, 0), Component2(outline, 1), kGrey, 2, 1.5);
    if (cut.empty()) {
      const auto [top, bottom] = DepthRange(pass.obstacle);
      const std::string gap = pass.depth < top ? "path " + Meters(top - pass.depth) + " above"
                                               : "path " + Meters(pass.depth - bottom) + " below";
      // Above the outline, clear of the path that runs across it.
      Range outline_y;
      outline_y.Add(Component2(outline, 1));
      Label(pass.obstacle.position.x(), outline_y.hi + 0.03 * (outline_y.hi - outline_y.lo), gap,
            kGrey, 0.5);
    }
    if (const auto it = record.obstacle_tracks.find(id);
        it != record.obstacle_tracks.end() && it->second.positions.size() >= 2 &&
        (it->second.positions.back() - it->second.positions.front()).norm() > 1e-6) {
      Line(Component(it->second.positions, 0), Component(it->second.positions, 1), kGrey, 3, 1.0);
    }
  }
  if (spec.mission.goal) {
    const GoalSpec& goal = *spec.mission.goal;
    const auto gx =
        Ellipse(goal.position.x(), goal.position.y(), goal.tolerance, goal.tolerance, true);
    const auto gy =
        Ellipse(goal.position.x(), goal.position.y(), goal.tolerance, goal.tolerance, false);
    if (measure) {
      x->Add(gx), y->Add(gy);
    } else {
      Line(gx, gy, kGreen, 1, 2.0);
      Marker(goal.position.x(), goal.position.y(), kGreen, 5);
    }
  }
}

struct Panel {
  std::string name;   // trajectory series
  std::string label;  // axis label
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

// MPC state bounds by name, in the prediction model's state order.
void ApplyStateBounds(const WorldSpec& spec, std::vector<Panel>* panels) {
  const ControllerSpec& controller = spec.controller;
  if (controller.kind == "open_loop") return;
  const std::vector<std::string_view> order = InfoOf(controller.mpc.model).StateNames();
  const Eigen::VectorXd& lo = controller.mpc.state_min;
  const Eigen::VectorXd& hi = controller.mpc.state_max;
  for (Panel& panel : *panels) {
    for (size_t k = 0; k < order.size(); ++k) {
      if (order[k] != panel.name) continue;
      if (static_cast<size_t>(lo.size()) == order.size()) panel.lower = lo[k];
      if (static_cast<size_t>(hi.size()) == order.size()) panel.upper = hi[k];
    }
  }
}

std::vector<Panel> StatePanels(const std::vector<const TrajectoryRecord*>& runs) {
  std::vector<Panel> panels = {
      {"u", "u (m/s)"}, {"v", "v (m/s)"}, {"r", "r (rad/s)"}, {"psi", "#gq (rad)"}};
  // Depth-plane states only when some run leaves the horizontal plane.
  bool vertical_motion = false;
  for (const TrajectoryRecord* t : runs) {
    Range z;
    z.Add(t->Series("z"));
    Range theta;
    theta.Add(t->Series("theta"));
    vertical_motion |= (z.hi - z.lo) > 0.05 || (theta.hi - theta.lo) > 0.01;
  }
  if (vertical_motion) {
    panels.insert(panels.end(),
                  {{"w", "w (m/s)"}, {"q", "q (rad/s)"}, {"theta", "#gh (rad)"}, {"z", "z (m)"}});
  }
  return panels;
}

std::vector<Panel> InputPanels(const TrajectoryRecord& trajectory, const ActuationSpec& a) {
  std::vector<Panel> panels;
  if (trajectory.input_names.size() == 3) {
    panels = {{"thrust", "T (N)", a.thrust.min, a.thrust.max},
              {"rudder", "#gd#dr#u (rad)", a.rudder.min, a.rudder.max},
              {"stern", "#gd#ds#u (rad)", a.stern.min, a.stern.max}};
  } else {
    const char* labels[] = {"X (N)", "Y (N)", "Z (N)", "K (N m)", "M (N m)", "N (N m)"};
    for (size_t k = 0; k < trajectory.input_names.size() && k < 6; ++k) {
      panels.push_back({trajectory.input_names[k], labels[k], a.tau_min[k], a.tau_max[k]});
    }
  }
  return panels;
}

void DrawTimePanels(const std::vector<Panel>& panels, const std::vector<PlotRun>& runs,
                    const std::string& title) {
  const int columns = panels.size() > 4 ? 2 : 1;
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  plssub(columns, rows);
  plschr(0, 0.9);
  for (const Panel& panel : panels) {
    pladv(0);
    Range t, y;
    for (const PlotRun& run : runs) {
      t.Add(run.record->trajectory.t);
      y.Add(run.record->trajectory.Series(panel.name));
    }
    y.Add(panel.lower);
    y.Add(panel.upper);
    const Range tr = t.Padded(0.0, 0.5), yr = y.Padded(0.08, 1e-3);
    plcol0(kInk);
    plvsta();
    plwind(tr.lo, tr.hi, yr.lo, yr.hi);
    plbox("bcnstg", 0, 0, "bcnstvg", 0, 0);
    pllab("t (s)", panel.label.c_str(), &panel == &panels.front() ? title.c_str() : "");
    HorizontalLine(tr.lo, tr.hi, panel.lower, kRed);
    HorizontalLine(tr.lo, tr.hi, panel.upper, kRed);
    for (size_t i = 0; i < runs.size(); ++i) {
      const TrajectoryRecord& trajectory = runs[i].record->trajectory;
      Line(trajectory.t, trajectory.Series(panel.name), kRunColors[i % std::size(kRunColors)]);
    }
  }
  plssub(1, 1);
}

std::vector<double> TrackingError(const TrajectoryRecord& trajectory, int axis) {
  std::vector<double> out;
  for (int i = 0; i < trajectory.rows(); ++i) {
    const Vec3 e = trajectory.states[i].position - trajectory.reference[i];
    out.push_back(axis < 0 ? e.norm() : e[axis]);
  }
  return out;
}

void Append(std::vector<fs::path>* all, const std::vector<fs::path>& more) {
  all->insert(all->end(), more.begin(), more.end());
}

void DrawTopView(const std::vector<PlotRun>& runs, const std::string& title) {
  Range x, y;
  for (const PlotRun& run : runs) {
    const std::vector<Vec3> path = Positions(run.record->trajectory);
    x.Add(Component(path, 0));
    y.Add(Component(path, 1));
    if (run.record->trajectory.has_reference()) {
      x.Add(Component(run.record->trajectory.reference, 0));
      y.Add(Component(run.record->trajectory.reference, 1));
    }
    for (const PlanStep& route : run.record->routes) {
      x.Add(Component(route.points, 0));
      y.Add(Component(route.points, 1));
    }
    DrawTopViewExtras(*run.record, *run.world, &x, &y, true);
  }
  const Range xp = x.Padded(), yp = y.Padded();
  Axes(xp, yp, true, "x (m)", "y (m)", title);
  DrawTopViewExtras(*runs.front().record, *runs.front().world, nullptr, nullptr, false);
  std::vector<std::pair<double, double>> drawn, markers;
  if (const auto& goal = runs.front().world->spec.mission.goal) {
    markers.emplace_back(goal->position.x(), goal->position.y());
  }
  for (const PlotRun& run : runs) {
    if (!run.record->trajectory.states.empty()) {
      const Vec3& start = run.record->trajectory.states.front().position;
      markers.emplace_back(start.x(), start.y());
    }
    for (const VehicleState& state : run.record->trajectory.states) {
      drawn.emplace_back(state.position.x(), state.position.y());
    }
    for (const PlanStep& route : run.record->routes) {
      for (const Vec3& p : route.points) drawn.emplace_back(p.x(), p.y());
    }
    for (size_t i = 0; i < run.world->spec.obstacles.size(); ++i) {
      const ClosestPass pass = FindClosestPass(*run.world, *run.record, static_cast<int>(i));
      for (const Vec2& p : FootprintOutline(pass.obstacle)) drawn.emplace_back(p.x(), p.y());
    }
  }
  std::vector<std::string> labels;
  std::vector<int> colors, styles;
  for (size_t i = 0; i < runs.size(); ++i) {
    const TrajectoryRecord& trajectory = runs[i].record->trajectory;
    const int color = kRunColors[i % std::size(kRunColors)];
    if (trajectory.has_reference() && (i == 0 || runs.size() > 1)) {
      Line(Component(trajectory.reference, 0), Component(trajectory.reference, 1), kInk, 2, 1.5);
    }
    const std::vector<PlanStep>& routes = runs[i].record->routes;
    ForEachRoute(*runs[i].record, [&routes](size_t r, int style, double width) {
      Line(Component(routes[r].points, 0), Component(routes[r].points, 1), kRoute, style, width);
    });
    const std::vector<Vec3> path = Positions(trajectory);
    Line(Component(path, 0), Component(path, 1), color);
    Marker(path.front().x(), path.front().y(), color, 4);
    labels.push_back(runs[i].label);
    colors.push_back(color);
    styles.push_back(1);
  }
  const TrajectoryRecord& first = runs.front().record->trajectory;
  if (first.has_reference()) {
    labels.push_back("reference");
    colors.push_back(kInk);
    styles.push_back(2);
  }
  std::vector<const RunRecord*> records;
  for (const PlotRun& run : runs) records.push_back(run.record);
  AddRouteLegend(records, &labels, &colors, &styles);
  if (!runs.front().world->spec.obstacles.empty()) {
    labels.insert(labels.end(), {"obstacle cut at the path's depth", "obstacle outline"});
    colors.insert(colors.end(), {kRed, kGrey});
    styles.insert(styles.end(), {1, 2});
  }
  if (runs.size() == 1) {
    if (const int row = MinClearanceRow(first); row >= 0) {
      const Vec3& p = first.states[row].position;
      Marker(p.x(), p.y(), kMagenta, 17, 1.2);
      Label(p.x(), p.y(), "  min clearance " + Meters(first.clearance[row]), kMagenta);
    }
  }
  // plenv with equal aspect widens one range beyond xp/yp; the box corners follow the data's.
  Legend(labels, colors, styles, EmptiestCorner(drawn, xp.lo, xp.hi, yp.lo, yp.hi, markers));
}

// Distance travelled along the path at each row (3-D arc length).
std::vector<double> ArcLength(const std::vector<Vec3>& path) {
  std::vector<double> s(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + (path[i] - path[i - 1]).norm();
  return s;
}

// A 3-D world: the path or its reference changes depth by more than half a metre.
bool HasVerticalMotion(const TrajectoryRecord& trajectory) {
  Range z;
  for (const VehicleState& state : trajectory.states) z.Add(state.position.z());
  for (const Vec3& p : trajectory.reference) z.Add(p.z());
  return z.hi - z.lo > 0.5;
}

void Line3(const std::vector<Vec3>& points, int color, int style, double width, double z_sign) {
  if (points.size() < 2) return;
  const auto x = Component(points, 0), y = Component(points, 1), z = Component(points, 2, z_sign);
  plcol0(color);
  pllsty(style);
  plwidth(width);
  plline3(static_cast<PLINT>(x.size()), x.data(), y.data(), z.data());
  pllsty(1);
  plwidth(1.0);
}

// The 3-D path: box ranges fitted to the path, the reference, the goal and the obstacles (as
// placed at the closest pass), all three axes at one scale so distances read true.
void DrawPath3d(const RunRecord& record, const World& world, const std::string& title) {
  const TrajectoryRecord& trajectory = record.trajectory;
  const WorldSpec& spec = world.spec;
  const std::vector<Vec3> path = Positions(trajectory);
  std::vector<std::vector<Polyline3>> wireframes;
  Range x, y, h;  // h = -z, up
  const auto add = [&](const Vec3& p) { x.Add(p.x()), y.Add(p.y()), h.Add(-p.z()); };
  for (const Vec3& p : path) add(p);
  for (const Vec3& p : trajectory.reference) add(p);
  for (const PlanStep& route : record.routes) {
    for (const Vec3& p : route.points) add(p);
  }
  if (spec.mission.goal) add(spec.mission.goal->position);
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    wireframes.push_back(Wireframe(FindClosestPass(world, record, static_cast<int>(i)).obstacle));
    for (const Polyline3& line : wireframes.back()) {
      for (const Vec3& p : line) add(p);
    }
  }
  const double seabed = spec.environment.seabed_depth;
  if (std::isfinite(seabed)) h.Add(-seabed);
  // Equal scale: every axis gets the same metres per unit of box.
  const Range xr = x.Padded(0.03, 1.0), yr = y.Padded(0.03, 1.0), hr = h.Padded(0.03, 1.0);
  const double span = std::max({xr.hi - xr.lo, yr.hi - yr.lo, hr.hi - hr.lo});
  const double scale = 1.6 / span;
  pladv(0);
  plvpor(0.0, 1.0, 0.0, 0.92);
  plwind(-1.35, 1.35, -1.05, 1.65);
  plcol0(kInk);
  plw3d(scale * (xr.hi - xr.lo), scale * (yr.hi - yr.lo), scale * (hr.hi - hr.lo), xr.lo, xr.hi,
        yr.lo, yr.hi, hr.lo, hr.hi, 30.0, 35.0);
  // At equal scale a shallow run gets a short vertical axis: about three labelled ticks per 0.9
  // box units of height (at least one), at a 1-2-5 step, instead of PLplot's crowded default.
  const double box_height = scale * (hr.hi - hr.lo);  // 1.6 when depth is the longest span
  const double rough_step = (hr.hi - hr.lo) / std::max(1.0, 3.0 * box_height / 0.9);
  const double decade = std::pow(10.0, std::floor(std::log10(rough_step)));
  const double z_step = decade * (rough_step >= 5 * decade   ? 5.0
                                  : rough_step >= 2 * decade ? 2.0
                                                             : 1.0);
  plbox3("bnstu", "x (m)", 0, 0, "bnstu", "y (m)", 0, 0, "bcdmstv", "-z (m)", z_step, 0);
  plmtex("t", 1.0, 0.5, 0.5, title.c_str());
  if (std::isfinite(seabed)) {  // the seabed as a grid at its depth
    const int lines = 10;
    for (int k = 0; k <= lines; ++k) {
      const double fx = xr.lo + (xr.hi - xr.lo) * k / lines;
      const double fy = yr.lo + (yr.hi - yr.lo) * k / lines;
      Line3({Vec3(fx, yr.lo, seabed), Vec3(fx, yr.hi, seabed)}, kSand, 1, 1.0, -1.0);
      Line3({Vec3(xr.lo, fy, seabed), Vec3(xr.hi, fy, seabed)}, kSand, 1, 1.0, -1.0);
    }
  }
  for (const auto& wireframe : wireframes) {
    for (const Polyline3& line : wireframe) Line3(line, kBrown, 1, 1.0, -1.0);
  }
  for (const auto& [id, track] : record.obstacle_tracks)
    Line3(track.positions, kGrey, 3, 1.0, -1.0);
  if (trajectory.has_reference()) Line3(trajectory.reference, kInk, 2, 1.5, -1.0);
  ForEachRoute(record, [&record](size_t r, int style, double width) {
    Line3(record.routes[r].points, kRoute, style, width, -1.0);
  });
  // The path's shadow on the floor of the box and drop lines down to it make its depth read.
  std::vector<Vec3> shadow;
  for (const Vec3& p : path) shadow.emplace_back(p.x(), p.y(), -hr.lo);
  Line3(shadow, kGrey, 1, 1.0, -1.0);
  for (size_t i = 0; i < path.size(); i += std::max<size_t>(1, path.size() / 12)) {
    Line3({path[i], shadow[i]}, kGrey, 3, 0.8, -1.0);
  }
  Line3(path, kBlue, 1, 2.5, -1.0);
  const auto point = [](const Vec3& p, int color, int symbol) {
    PLFLT px = p.x(), py = p.y(), pz = -p.z();
    plcol0(color);
    plschr(0, 1.6);
    plpoin3(1, &px, &py, &pz, symbol);
    plschr(0, 1.0);
  };
  point(path.front(), kBlue, 4);
  if (spec.mission.goal) point(spec.mission.goal->position, kGreen, 5);
  std::vector<std::string> labels = {"path (o start)", "path's shadow on the floor"};
  std::vector<int> colors = {kBlue, kGrey}, styles = {1, 1};
  if (spec.mission.goal)
    labels.push_back("goal (x)"), colors.push_back(kGreen), styles.push_back(1);
  if (!spec.obstacles.empty())
    labels.push_back("obstacles"), colors.push_back(kBrown), styles.push_back(1);
  if (std::isfinite(seabed))
    labels.push_back("seabed"), colors.push_back(kSand), styles.push_back(1);
  if (trajectory.has_reference())
    labels.push_back("reference"), colors.push_back(kInk), styles.push_back(2);
  AddRouteLegend({&record}, &labels, &colors, &styles);
  Legend(labels, colors, styles);
}

// A route's points as distances along the path: it starts where the vehicle was when it was
// planned (`s` is the path's arc length per trajectory row).
std::vector<double> RouteDistances(const PlanStep& route, const TrajectoryRecord& trajectory,
                                   const std::vector<double>& s) {
  const auto row = std::lower_bound(trajectory.t.begin(), trajectory.t.end(), route.t);
  double at = s.empty() ? 0.0 : s[std::min<size_t>(row - trajectory.t.begin(), s.size() - 1)];
  std::vector<double> out;
  for (size_t k = 0; k < route.points.size(); ++k) {
    if (k > 0) at += (route.points[k] - route.points[k - 1]).norm();
    out.push_back(at);
  }
  return out;
}

// Depth vs distance along the path, depth growing downwards, with each obstacle's vertical
// extent on the vertical lines through the path where the path passes over or under it.
void DrawDepthProfile(const RunRecord& record, const World& world, const std::string& title) {
  const TrajectoryRecord& trajectory = record.trajectory;
  const std::vector<Vec3> path = Positions(trajectory);
  const std::vector<double> s = ArcLength(path);
  struct Span {
    std::vector<double> s, top, bottom;
  };
  std::vector<Span> spans;  // contiguous stretches under or over an obstacle
  Range sr, zr;
  sr.Add(s);
  zr.Add(Component(path, 2));
  for (const Vec3& p : trajectory.reference) zr.Add(p.z());
  std::vector<std::vector<double>> route_s;  // each route's points as distances along the path
  for (const PlanStep& route : record.routes) {
    route_s.push_back(RouteDistances(route, trajectory, s));
    sr.Add(route_s.back());
    zr.Add(Component(route.points, 2));
  }
  for (size_t i = 0; i < world.spec.obstacles.size(); ++i) {
    Span span;
    const auto close = [&] {
      if (!span.s.empty()) spans.push_back(std::move(span));
      span = {};
    };
    for (int row = 0; row < trajectory.rows(); ++row) {
      const PlacedObstacle placed =
          PlaceObstacle(world, record, static_cast<int>(i), trajectory.t[row]);
      const auto extent = VerticalExtent(placed, path[row].head<2>());
      if (!extent) {
        close();
        continue;
      }
      span.s.push_back(s[row]);
      span.top.push_back(extent->first);
      span.bottom.push_back(extent->second);
      zr.Add(extent->first), zr.Add(extent->second);
    }
    close();
  }
  const double seabed = world.spec.environment.seabed_depth;
  if (std::isfinite(seabed)) zr.Add(seabed);
  const Range sp = sr.Padded(0.0, 0.5), zp = zr.Padded(0.08, 0.5);
  pladv(0);
  plcol0(kInk);
  plvsta();
  plwind(sp.lo, sp.hi, zp.hi, zp.lo);  // reversed: depth grows downwards
  if (std::isfinite(seabed)) {
    Fill({Vec2(sp.lo, seabed), Vec2(sp.hi, seabed), Vec2(sp.hi, zp.hi), Vec2(sp.lo, zp.hi)}, kSand);
  }
  for (const Span& span : spans) {
    Polyline2 polygon;
    for (size_t k = 0; k < span.s.size(); ++k) polygon.emplace_back(span.s[k], span.top[k]);
    for (size_t k = span.s.size(); k-- > 0;) polygon.emplace_back(span.s[k], span.bottom[k]);
    if (span.s.size() == 1) {  // a single row: a short vertical bar
      Line({span.s[0], span.s[0]}, {span.top[0], span.bottom[0]}, kRed, 1, 3.0);
      continue;
    }
    Fill(polygon, kObstacleFill);
    polygon.push_back(polygon.front());
    Line(Component2(polygon, 0), Component2(polygon, 1), kRed, 1, 1.5);
  }
  plcol0(kInk);
  plbox("bcnstg", 0, 0, "bcnstvg", 0, 0);
  pllab("distance along the path (m)", "depth z (m)", title.c_str());
  if (trajectory.has_reference()) {
    Line(s, Component(trajectory.reference, 2), kInk, 2, 1.5);
  }
  ForEachRoute(record, [&](size_t r, int style, double width) {
    Line(route_s[r], Component(record.routes[r].points, 2), kRoute, style, width);
  });
  Line(s, Component(path, 2), kBlue, 1, 2.5);
  if (const int row = MinClearanceRow(trajectory); row >= 0) {
    Marker(s[row], path[row].z(), kMagenta, 17, 1.2);
    Label(s[row], path[row].z(), "  min clearance " + Meters(trajectory.clearance[row]), kMagenta);
  }
  std::vector<std::string> labels = {"path"};
  std::vector<int> colors = {kBlue}, styles = {1};
  if (trajectory.has_reference())
    labels.push_back("reference"), colors.push_back(kInk), styles.push_back(2);
  AddRouteLegend({&record}, &labels, &colors, &styles);
  labels.push_back("obstacle above/below the path"), colors.push_back(kRed), styles.push_back(1);
  if (std::isfinite(seabed))
    labels.push_back("seabed"), colors.push_back(kBrown), styles.push_back(1);
  std::vector<std::pair<double, double>> drawn;  // as (s, -z): the top of the plot is shallow
  for (size_t i = 0; i < path.size(); ++i) drawn.emplace_back(s[i], -path[i].z());
  for (const Span& span : spans) {
    for (size_t k = 0; k < span.s.size(); ++k) {
      drawn.emplace_back(span.s[k], -span.top[k]), drawn.emplace_back(span.s[k], -span.bottom[k]);
    }
  }
  Legend(labels, colors, styles, EmptiestCorner(drawn, sp.lo, sp.hi, -zp.hi, -zp.lo));
}

// Hull clearance vs time: contact at 0, the MPC's safety margin, the world's expected minimum
// and the minimum reached.
void DrawClearance(const TrajectoryRecord& trajectory, const WorldSpec& spec,
                   const std::string& title) {
  std::vector<double> t, c;
  for (int i = 0; i < trajectory.rows(); ++i) {
    if (std::isfinite(trajectory.clearance[i])) {
      t.push_back(trajectory.t[i]);
      c.push_back(trajectory.clearance[i]);
    }
  }
  const bool mpc = spec.controller.kind != "open_loop";
  const double margin = spec.controller.mpc.safety_margin;
  Range tr, cr;
  tr.Add(trajectory.t);
  cr.Add(c);
  cr.Add(0.0);
  if (mpc) cr.Add(margin);
  if (spec.expect.min_clearance_m) cr.Add(*spec.expect.min_clearance_m);
  const Range tp = tr.Padded(0.0, 0.5), cp = cr.Padded(0.05, 0.25);
  Axes(tp, cp, false, "t (s)", "clearance (m)", title);
  std::vector<std::string> labels = {"hull clearance"};
  std::vector<int> colors = {kBlue}, styles = {1};
  Line({tp.lo, tp.hi}, {0.0, 0.0}, kRed, 1, 1.5);
  labels.push_back("contact"), colors.push_back(kRed), styles.push_back(1);
  if (mpc) {
    HorizontalLine(tp.lo, tp.hi, margin, kOrange);
    labels.push_back("MPC safety margin"), colors.push_back(kOrange), styles.push_back(2);
  }
  if (spec.expect.min_clearance_m) {
    HorizontalLine(tp.lo, tp.hi, *spec.expect.min_clearance_m, kGreen);
    labels.push_back("expected minimum"), colors.push_back(kGreen), styles.push_back(2);
  }
  Line(t, c, kBlue);
  if (const int row = MinClearanceRow(trajectory); row >= 0) {
    Marker(trajectory.t[row], trajectory.clearance[row], kMagenta, 17, 1.2);
    Label(trajectory.t[row], trajectory.clearance[row],
          "  min " + Meters(trajectory.clearance[row]), kMagenta);
  }
  Legend(labels, colors, styles);
}

// Per control step: the solve's wall time against the control period (the real-time budget)
// and its iterations. A failed solve (the command was a fallback) is a red vertical line
// through both panels and a red dot; a step where GP-MPC applied the nominal MPC is an orange
// dot.
void DrawSolves(const std::vector<SolveStep>& solves, double period_ms, const std::string& title) {
  std::vector<double> t, failed_t;
  int nominal_steps = 0;
  for (const SolveStep& step : solves) {
    t.push_back(step.t);
    if (step.failed) failed_t.push_back(step.t);
    nominal_steps += step.nominal_fallback;
  }
  Range tr;
  tr.Add(t);
  const Range tp = tr.Padded(0.0, 0.5);
  const auto panel = [&](const std::function<double(const SolveStep&)>& value, double budget,
                         const char* label, const std::string& panel_title) {
    std::vector<double> y;
    for (const SolveStep& step : solves) y.push_back(value(step));
    pladv(0);
    Range yr;
    yr.Add(y);
    yr.Add(0.0);
    yr.Add(budget);
    const Range yp = yr.Padded(0.05, 0.5);
    plcol0(kInk);
    plvsta();
    plwind(tp.lo, tp.hi, yp.lo, yp.hi);
    plbox("bcnstg", 0, 0, "bcnstvg", 0, 0);
    pllab("t (s)", label, panel_title.c_str());
    HorizontalLine(tp.lo, tp.hi, budget, kOrange);
    for (double f : failed_t) Line({f, f}, {yp.lo, yp.hi}, kRed, 1, 2.5);
    Line(t, y, kBlue, 1, 1.5);
    for (size_t i = 0; i < solves.size(); ++i) {
      if (solves[i].nominal_fallback) Marker(t[i], y[i], kOrange, 17);
      if (solves[i].failed) Marker(t[i], y[i], kRed, 17);
    }
  };
  plssub(1, 2);
  plschr(0, 0.9);
  panel([](const SolveStep& step) { return step.solve_ms; }, period_ms, "solve time (ms)", title);
  std::vector<std::string> labels = {"solve time", "control period"};
  std::vector<int> colors = {kBlue, kOrange}, styles = {1, 2};
  if (!failed_t.empty()) {
    labels.push_back("failed solve (" + std::to_string(failed_t.size()) + ")");
    colors.push_back(kRed), styles.push_back(1);
  }
  if (nominal_steps > 0) {
    labels.push_back("nominal MPC applied (" + std::to_string(nominal_steps) + ", dots)");
    colors.push_back(kOrange), styles.push_back(1);
  }
  Legend(labels, colors, styles);
  panel([](const SolveStep& step) { return static_cast<double>(step.iterations); },
        std::numeric_limits<double>::quiet_NaN(), "iterations", "");
  plssub(1, 1);
}

}  // namespace

std::vector<fs::path> WriteRunPlots(const RunRecord& record, const World& world,
                                    const fs::path& out_dir) {
  fs::create_directories(out_dir);
  const WorldSpec& spec = world.spec;
  const std::string label = spec.name.empty() ? record.directory.filename().string() : spec.name;
  const std::vector<PlotRun> runs = {{"path", &record, &world}};
  const TrajectoryRecord& trajectory = record.trajectory;
  std::vector<fs::path> written;

  Append(&written, Figure(out_dir / "path_3d",
                          [&] { DrawPath3d(record, world, label + ": 3-D path (equal scale)"); }));
  Append(&written, Figure(out_dir / "top_view", [&] { DrawTopView(runs, label + ": top view"); }));
  if (HasVerticalMotion(trajectory)) {
    Append(&written, Figure(out_dir / "depth_profile",
                            [&] { DrawDepthProfile(record, world, label + ": depth profile"); }));
  }
  if (MinClearanceRow(trajectory) >= 0) {
    Append(&written, Figure(out_dir / "clearance",
                            [&] { DrawClearance(trajectory, spec, label + ": clearance"); }));
  }

  if (!record.solves.empty()) {
    Append(&written, Figure(out_dir / "mpc_solves", [&] {
      DrawSolves(record.solves, 1e3 * spec.controller.period, label + ": solves per control step");
    }));
  }

  std::vector<Panel> states = StatePanels({&trajectory});
  ApplyStateBounds(spec, &states);
  Append(&written, Figure(out_dir / "states", [&] {
    DrawTimePanels(states, runs, label + ": states (red dashed: MPC bounds)");
  }));
  if (!trajectory.input_names.empty()) {
    const std::vector<Panel> inputs = InputPanels(trajectory, spec.vehicle.actuation);
    Append(&written, Figure(out_dir / "inputs", [&] {
      DrawTimePanels(inputs, runs, label + ": inputs (red dashed: actuation limits)");
    }));
  }
  if (trajectory.has_reference()) {
    Append(&written, Figure(out_dir / "tracking_error", [&] {
      Range t, e;
      t.Add(trajectory.t);
      for (int axis = -1; axis < 3; ++axis) e.Add(TrackingError(trajectory, axis));
      Axes(t.Padded(0.0), e.Padded(0.05, 0.05), false, "t (s)", "error (m)",
           label + ": tracking error");
      const int colors[] = {kInk, kRed, kGreen, kBlue};
      for (int axis = -1; axis < 3; ++axis) {
        Line(trajectory.t, TrackingError(trajectory, axis), colors[axis + 1], axis < 0 ? 1 : 2,
             axis < 0 ? 2.5 : 1.5);
      }
      Legend({"|p - p#dref#u|", "e#dx#u", "e#dy#u", "e#dz#u"}, {kInk, kRed, kGreen, kBlue},
             {1, 2, 2, 2});
    }));
  }
  return written;
}

std::vector<fs::path> WriteComparisonPlots(const std::vector<PlotRun>& runs,
                                           const fs::path& out_dir) {
  if (runs.empty()) throw std::invalid_argument("comparison plots: no runs");
  fs::create_directories(out_dir);
  std::vector<fs::path> written;
  Append(&written,
         Figure(out_dir / "compare_top_view", [&] { DrawTopView(runs, "comparison: top view"); }));
  std::vector<const TrajectoryRecord*> trajectories;
  for (const PlotRun& run : runs) trajectories.push_back(&run.record->trajectory);
  const std::vector<Panel> states = StatePanels(trajectories);
  Append(&written, Figure(out_dir / "compare_states",
                          [&] { DrawTimePanels(states, runs, "comparison: states"); }));
  const bool all_tracking = std::all_of(runs.begin(), runs.end(), [](const PlotRun& r) {
    return r.record->trajectory.has_reference();
  });
  if (all_tracking) {
    Append(&written, Figure(out_dir / "compare_tracking_error", [&] {
      Range t, e;
      for (const PlotRun& run : runs) {
        t.Add(run.record->trajectory.t);
        e.Add(TrackingError(run.record->trajectory, -1));
      }
      Axes(t.Padded(0.0), e.Padded(0.05, 0.05), false, "t (s)", "|p - p#dref#u| (m)",
           "comparison: tracking error");
      std::vector<std::string> labels;
      std::vector<int> colors, styles;
      for (size_t i = 0; i < runs.size(); ++i) {
        const int color = kRunColors[i % std::size(kRunColors)];
        Line(runs[i].record->trajectory.t, TrackingError(runs[i].record->trajectory, -1), color);
        labels.push_back(runs[i].label);
        colors.push_back(color);
        styles.push_back(1);
      }
      Legend(labels, colors, styles);
    }));
  }
  return written;
}

std::vector<fs::path> WriteRatePlot(const fs::path& stem, const std::string& title,
                                    const std::string& x_label, const RateSeries& series) {
  fs::create_directories(stem.parent_path());
  return Figure(stem, [&] {
    Range x;
    x.Add(series.x);
    const bool categorical = !series.tick_labels.empty();
    Range xr = categorical ? Range{-0.5, static_cast<double>(series.tick_labels.size()) - 0.5}
                           : x.Padded(0.08, 1e-9);
    plcol0(kInk);
    plenv(xr.lo, xr.hi, -0.05, 1.05, 0, categorical ? -2 : 2);
    if (categorical) {
      plbox("bc", 0, 0, "bcnstg", 0.2, 0);
      for (size_t i = 0; i < series.tick_labels.size(); ++i) {
        const double position = (static_cast<double>(i) + 0.5) / series.tick_labels.size();
        plmtex("b", 1.5, position, 0.5, series.tick_labels[i].c_str());
      }
    }
    pllab(x_label.c_str(), "success rate (Wilson 95 %)", title.c_str());
    const size_t n = series.x.size();
    if (n == 0) return;
    plcol0(kBlue);
    plwidth(2.0);
    plerry(static_cast<PLINT>(n), series.x.data(), series.lower.data(), series.upper.data());
    plline(static_cast<PLINT>(n), series.x.data(), series.rate.data());
    plwidth(1.0);
    plpoin(static_cast<PLINT>(n), series.x.data(), series.rate.data(), 17);
  });
}

std::vector<fs::path> WriteHistogramPlot(const fs::path& stem, const std::string& title,
                                         const std::string& x_label,
                                         const std::vector<double>& values, int bins) {
  fs::create_directories(stem.parent_path());
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  return Figure(stem, [&] {
    Range x;
    x.Add(finite);
    const Range xr = x.Padded(0.02, 1e-3);
    std::vector<double> counts(std::max(1, bins), 0.0);
    const double width = (xr.hi - xr.lo) / counts.size();
    for (double v : finite) {
      const size_t bin = std::min(counts.size() - 1, static_cast<size_t>((v - xr.lo) / width));
      counts[bin] += 1.0;
    }
    const double top = *std::max_element(counts.begin(), counts.end());
    plcol0(kInk);
    plenv(xr.lo, xr.hi, 0.0, std::max(1.0, top * 1.1), 0, 0);
    pllab(x_label.c_str(), "runs", title.c_str());
    for (size_t i = 0; i < counts.size(); ++i) {
      if (counts[i] == 0) continue;
      PLFLT bx[] = {xr.lo + i * width, xr.lo + (i + 1) * width, xr.lo + (i + 1) * width,
                    xr.lo + i * width};
      PLFLT by[] = {0, 0, counts[i], counts[i]};
      plcol0(kCyan);
      plfill(4, bx, by);
      plcol0(kInk);
      plline(4, bx, by);
    }
  });
}

std::vector<fs::path> WriteCdfPlot(
    const fs::path& stem, const std::string& title, const std::string& x_label,
    const std::vector<std::pair<std::string, std::vector<double>>>& samples) {
  fs::create_directories(stem.parent_path());
  return Figure(stem, [&] {
    Range x;
    for (const auto& [label, values] : samples) x.Add(values);
    plcol0(kInk);
    plenv(x.Padded(0.02, 1e-3).lo, x.Padded(0.02, 1e-3).hi, 0.0, 1.02, 0, 0);
    pllab(x_label.c_str(), "fraction of runs", title.c_str());
    std::vector<std::string> labels;
    std::vector<int> colors, styles;
    for (size_t k = 0; k < samples.size(); ++k) {
      std::vector<double> sorted;
      for (double v : samples[k].second) {
        if (std::isfinite(v)) sorted.push_back(v);
      }
      if (sorted.empty()) continue;
      std::sort(sorted.begin(), sorted.end());
      std::vector<double> sx, sy;  // a step function
      for (size_t i = 0; i < sorted.size(); ++i) {
        sx.push_back(sorted[i]);
        sy.push_back(static_cast<double>(i) / sorted.size());
        sx.push_back(sorted[i]);
        sy.push_back(static_cast<double>(i + 1) / sorted.size());
      }
      const int color = kRunColors[k % std::size(kRunColors)];
      Line(sx, sy, color);
      labels.push_back(samples[k].first);
      colors.push_back(color);
      styles.push_back(1);
    }
    Legend(labels, colors, styles);
  });
}

std::vector<fs::path> WritePathOverlayPlot(const fs::path& stem, const std::string& title,
                                           const std::vector<PlotRun>& runs,
                                           const std::vector<bool>& succeeded) {
  if (runs.empty()) throw std::invalid_argument("path overlay: no runs");
  fs::create_directories(stem.parent_path());
  return Figure(stem, [&] {
    Range x, y;
    for (const PlotRun& run : runs) {
      const std::vector<Vec3> path = Positions(run.record->trajectory);
      x.Add(Component(path, 0));
      y.Add(Component(path, 1));
    }
    DrawTopViewExtras(*runs.front().record, *runs.front().world, &x, &y, true);
    Axes(x.Padded(), y.Padded(), true, "x (m)", "y (m)", title);
    for (size_t i = 0; i < runs.size(); ++i) {
      const std::vector<Vec3> path = Positions(runs[i].record->trajectory);
      Line(Component(path, 0), Component(path, 1),
           i < succeeded.size() && succeeded[i] ? kBlue : kRed, 1, 1.0);
    }
    DrawTopViewExtras(*runs.front().record, *runs.front().world, nullptr, nullptr, false);
    Legend({"succeeded", "failed"}, {kBlue, kRed}, {1, 1});
  });
}

}  // namespace auvsim
