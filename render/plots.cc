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
        {255, 255, 255}, {20, 20, 20},   {214, 39, 40},  {31, 119, 180},  {44, 160, 44},
        {255, 127, 14},  {200, 60, 180}, {23, 190, 207}, {127, 127, 127}, {140, 86, 75}};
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

void Legend(const std::vector<std::string>& labels, const std::vector<int>& colors,
            const std::vector<int>& styles) {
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
           PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.01, 0.01, 0.08, kBackground,
           kInk, 1, 0, 0, n, options.data(), 0.8, 0.8, 1.6, 0.0, text_colors.data(), texts.data(),
           nullptr, nullptr, nullptr, nullptr, line_colors.data(), line_styles.data(),
           line_widths.data(), nullptr, nullptr, nullptr, nullptr);
}

std::vector<double> Ellipse(double cx, double cy, double a, double b, bool want_x) {
  std::vector<double> out;
  for (int i = 0; i <= 72; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 72;
    out.push_back(want_x ? cx + a * std::cos(angle) : cy + b * std::sin(angle));
  }
  return out;
}

// The x-y footprint of an obstacle at a centre: an ellipse, or the mesh's bounding rectangle.
struct Footprint {
  std::vector<double> x, y;
};

Footprint FootprintOf(const ObstacleSpec& obstacle, const Vec3& center) {
  if (const auto* e = std::get_if<EllipsoidSpec>(&obstacle)) {
    return {Ellipse(center.x(), center.y(), e->radii.x(), e->radii.y(), true),
            Ellipse(center.x(), center.y(), e->radii.x(), e->radii.y(), false)};
  }
  if (const auto* c = std::get_if<CylinderSpec>(&obstacle)) {
    return {Ellipse(center.x(), center.y(), c->radii.x(), c->radii.y(), true),
            Ellipse(center.x(), center.y(), c->radii.x(), c->radii.y(), false)};
  }
  // Meshes: a 1 m marker square (the mesh itself is not loaded for plotting).
  return {
      {center.x() - 0.5, center.x() + 0.5, center.x() + 0.5, center.x() - 0.5, center.x() - 0.5},
      {center.y() - 0.5, center.y() - 0.5, center.y() + 0.5, center.y() + 0.5, center.y() - 0.5}};
}

Vec3 SpecCenter(const ObstacleSpec& obstacle) {
  if (const auto* e = std::get_if<EllipsoidSpec>(&obstacle)) return e->position;
  if (const auto* c = std::get_if<CylinderSpec>(&obstacle)) return c->position;
  return std::get<MeshSpec>(obstacle).position;
}

std::vector<double> Component(const std::vector<Vec3>& points, int k, double sign = 1.0) {
  std::vector<double> out;
  for (const Vec3& p : points) out.push_back(sign * p[k]);
  return out;
}

std::vector<Vec3> Positions(const TrajectoryRecord& trajectory) {
  std::vector<Vec3> out;
  for (const VehicleState& s : trajectory.states) out.push_back(s.position);
  return out;
}

// Obstacles (start position solid, end position and centre track dashed when they moved) and
// the goal, added to an x-y plot. Extends `x` and `y` with what it draws when `measure`.
void DrawTopViewExtras(const RunRecord& record, const WorldSpec& spec, Range* x, Range* y,
                       bool measure) {
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const Vec3 start = SpecCenter(spec.obstacles[i]);
    std::vector<Vec3> centers = {start};
    if (const auto it = record.obstacle_tracks.find(static_cast<int>(i));
        it != record.obstacle_tracks.end() && !it->second.positions.empty()) {
      centers = it->second.positions;
    }
    const Footprint first = FootprintOf(spec.obstacles[i], centers.front());
    const Footprint last = FootprintOf(spec.obstacles[i], centers.back());
    if (measure) {
      x->Add(first.x), y->Add(first.y), x->Add(last.x), y->Add(last.y);
      continue;
    }
    Line(first.x, first.y, kInk, 1, 2.0);
    if ((centers.back() - centers.front()).norm() > 1e-6) {
      Line(last.x, last.y, kGrey, 2, 1.5);
      Line(Component(centers, 0), Component(centers, 1), kGrey, 3, 1.0);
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
      PLFLT px = goal.position.x(), py = goal.position.y();
      plcol0(kGreen);
      plpoin(1, &px, &py, 5);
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
    DrawTopViewExtras(*run.record, *run.spec, &x, &y, true);
  }
  Axes(x.Padded(), y.Padded(), true, "x (m)", "y (m)", title);
  DrawTopViewExtras(*runs.front().record, *runs.front().spec, nullptr, nullptr, false);
  std::vector<std::string> labels;
  std::vector<int> colors, styles;
  for (size_t i = 0; i < runs.size(); ++i) {
    const TrajectoryRecord& trajectory = runs[i].record->trajectory;
    const int color = kRunColors[i % std::size(kRunColors)];
    if (trajectory.has_reference() && (i == 0 || runs.size() > 1)) {
      Line(Component(trajectory.reference, 0), Component(trajectory.reference, 1), kInk, 2, 1.5);
    }
    const std::vector<Vec3> path = Positions(trajectory);
    Line(Component(path, 0), Component(path, 1), color);
    PLFLT sx = path.front().x(), sy = path.front().y();
    plcol0(color);
    plpoin(1, &sx, &sy, 4);
    labels.push_back(runs[i].label);
    colors.push_back(color);
    styles.push_back(1);
  }
  if (runs.front().record->trajectory.has_reference()) {
    labels.push_back("reference");
    colors.push_back(kInk);
    styles.push_back(2);
  }
  Legend(labels, colors, styles);
}

}  // namespace

std::vector<fs::path> WriteRunPlots(const RunRecord& record, const WorldSpec& spec,
                                    const fs::path& out_dir) {
  fs::create_directories(out_dir);
  const std::string label = spec.name.empty() ? record.directory.filename().string() : spec.name;
  const std::vector<PlotRun> runs = {{"path", &record, &spec}};
  const TrajectoryRecord& trajectory = record.trajectory;
  std::vector<fs::path> written;

  Append(&written, Figure(out_dir / "top_view", [&] { DrawTopView(runs, label + ": top view"); }));

  Append(&written, Figure(out_dir / "path_3d", [&] {
    const std::vector<Vec3> path = Positions(trajectory);
    Range x, y, h;
    x.Add(Component(path, 0)), y.Add(Component(path, 1)), h.Add(Component(path, 2, -1.0));
    if (trajectory.has_reference()) {
      x.Add(Component(trajectory.reference, 0));
      y.Add(Component(trajectory.reference, 1));
      h.Add(Component(trajectory.reference, 2, -1.0));
    }
    const Range xr = x.Padded(), yr = y.Padded(), hr = h.Padded();
    pladv(0);
    plvpor(0.0, 1.0, 0.0, 0.92);
    plwind(-1.0, 1.0, -0.9, 1.5);
    plcol0(kInk);
    plw3d(1.0, 1.0, 1.0, xr.lo, xr.hi, yr.lo, yr.hi, hr.lo, hr.hi, 30.0, 35.0);
    plbox3("bnstu", "x (m)", 0, 0, "bnstu", "y (m)", 0, 0, "bcdmnstuv", "-z (m)", 0, 0);
    plmtex("t", 1.0, 0.5, 0.5, (label + ": 3-D path").c_str());
    if (trajectory.has_reference()) {
      plcol0(kInk);
      pllsty(2);
      const auto rx = Component(trajectory.reference, 0), ry = Component(trajectory.reference, 1),
                 rz = Component(trajectory.reference, 2, -1.0);
      plline3(static_cast<PLINT>(rx.size()), rx.data(), ry.data(), rz.data());
      pllsty(1);
    }
    const auto px = Component(path, 0), py = Component(path, 1), pz = Component(path, 2, -1.0);
    plcol0(kBlue);
    plwidth(2.0);
    plline3(static_cast<PLINT>(px.size()), px.data(), py.data(), pz.data());
    plwidth(1.0);
  }));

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
    DrawTopViewExtras(*runs.front().record, *runs.front().spec, &x, &y, true);
    Axes(x.Padded(), y.Padded(), true, "x (m)", "y (m)", title);
    for (size_t i = 0; i < runs.size(); ++i) {
      const std::vector<Vec3> path = Positions(runs[i].record->trajectory);
      Line(Component(path, 0), Component(path, 1),
           i < succeeded.size() && succeeded[i] ? kBlue : kRed, 1, 1.0);
    }
    DrawTopViewExtras(*runs.front().record, *runs.front().spec, nullptr, nullptr, false);
    Legend({"succeeded", "failed"}, {kBlue, kRed}, {1, 1});
  });
}

}  // namespace auvsim
