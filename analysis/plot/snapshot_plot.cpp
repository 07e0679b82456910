#include "analysis/plot/snapshot_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "analysis/graph/nearest_neighbor.hpp"
#include "analysis/plot/canvas.hpp"

namespace analysis::plot {
namespace {

constexpr int kDiscSides = 16;
constexpr int kColourLevels = 256;  ///< colour changes are batched at this resolution
/// Below this disc radius in pixels, particles are binned into an image instead: a million
/// sub-pixel polygons take PLplot seconds and look the same.
constexpr double kMinDiscPixels = 1.5;

struct Window {
  double x0, x1, y0, y1;
};

/// See snapshot_frame: the percentile on each side and how far beyond it the frame reaches.
constexpr double kFramePercentile = 0.005;
constexpr double kOutlierReach = 0.5;

struct Extent {
  Window w{-1e-3, 1e-3, -1e-3, 1e-3};  // metres
  std::size_t outside = 0;
};

Extent frame_extent(const std::vector<Eigen::Vector3d>& x) {
  Extent e;
  if (x.empty()) return e;
  const std::size_t n = x.size();
  std::array<std::vector<double>, 2> v;
  for (int a = 0; a < 2; ++a) {
    v[a].reserve(n);
    for (const auto& p : x) v[a].push_back(p[a]);
    std::sort(v[a].begin(), v[a].end());
  }
  const auto at = [&](int a, double q) { return v[a][std::size_t(q * double(n - 1) + 0.5)]; };
  const double span = std::max(at(0, 1 - kFramePercentile) - at(0, kFramePercentile),
                               at(1, 1 - kFramePercentile) - at(1, kFramePercentile));
  std::array<double, 4> lim;
  for (int a = 0; a < 2; ++a) {
    lim[2 * a] = std::max(v[a].front(), at(a, kFramePercentile) - kOutlierReach * span);
    lim[2 * a + 1] = std::min(v[a].back(), at(a, 1 - kFramePercentile) + kOutlierReach * span);
  }
  e.w = {lim[0], lim[1], lim[2], lim[3]};
  for (const auto& p : x)
    if (p.x() < e.w.x0 || p.x() > e.w.x1 || p.y() < e.w.y0 || p.y() > e.w.y1) ++e.outside;
  return e;
}

double disc_radius(const std::vector<Eigen::Vector3d>& x, const SnapshotStyle& s) {
  if (s.radius > 0.0) return s.radius;
  const double d = median_nearest_neighbor_distance(x, {}, 2);
  return d > 0.0 ? 0.5 * d : 1e-3;
}

// Equal scale on both axes, the plot area on the left leaving room for a colour bar or legend.
Window draw_frame(plstream& pls, const Extent& e, double r, const SnapshotStyle& s, double right_edge) {
  Window w = e.w;
  const double pad = r + 0.03 * std::max(w.x1 - w.x0, w.y1 - w.y0);
  w = {(w.x0 - pad) * s.length_scale, (w.x1 + pad) * s.length_scale, (w.y0 - pad) * s.length_scale,
       (w.y1 + pad) * s.length_scale};
  pls.adv(0);
  pls.vpas(0.12, right_edge, 0.10, 0.92, (w.y1 - w.y0) / (w.x1 - w.x0));
  pls.wind(w.x0, w.x1, w.y0, w.y1);
  pls.col0(kInk);
  pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  const std::string xl = "x (" + s.length_unit + ")", yl = "y (" + s.length_unit + ")";
  const std::string title = e.outside == 0
                                ? s.title
                                : s.title + " (" + std::to_string(e.outside) +
                                      (e.outside == 1 ? " particle" : " particles") + " outside the frame)";
  pls.lab(xl.c_str(), yl.c_str(), title.c_str());
  return w;
}

void disc(plstream& pls, double cx, double cy, double r) {
  PLFLT xs[kDiscSides], ys[kDiscSides];
  for (int k = 0; k < kDiscSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kDiscSides;
    xs[k] = cx + r * std::cos(a);
    ys[k] = cy + r * std::sin(a);
  }
  pls.fill(kDiscSides, xs, ys);
}

// Page height that fits the data's aspect at full width, so wide scatter is not drawn small.
int page_height(const Extent& e, const SnapshotStyle& s, double right_edge) {
  const Window& w = e.w;
  if (!(w.x1 > w.x0) || !(w.y1 > w.y0)) return s.height;
  const double want = (right_edge - 0.12) * s.width * (w.y1 - w.y0) / (w.x1 - w.x0) / 0.82;
  return std::clamp(int(want) + 60, int(0.5 * s.width), s.height);
}

// Pixel size of the current viewport of a width x height page.
std::pair<int, int> viewport_pixels(plstream& pls) {
  PLFLT a, b, c, d;
  pls.gvpd(a, b, c, d);
  PLFLT xp, yp;
  PLINT w, h, xo, yo;
  pls.gpage(xp, yp, w, h, xo, yo);
  return {std::max(1, int((b - a) * w)), std::max(1, int((d - c) * h))};
}

bool use_raster(plstream& pls, const Window& w, double r, const SnapshotStyle& s) {
  return r * s.length_scale * viewport_pixels(pls).first / (w.x1 - w.x0) < kMinDiscPixels;
}

// Particles binned into one image cell per pixel; cell value = the highest colour position of
// its particles (cmap1, 0..1), empty cells (-1) are left unpainted.
void raster(plstream& pls, const Window& w, const std::vector<Eigen::Vector3d>& x,
            const std::vector<double>& t, const SnapshotStyle& s) {
  const auto [nx, ny] = viewport_pixels(pls);
  std::vector<std::vector<PLFLT>> grid(nx, std::vector<PLFLT>(ny, -1.0));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int a = int((x[i].x() * s.length_scale - w.x0) / (w.x1 - w.x0) * nx);
    const int b = int((x[i].y() * s.length_scale - w.y0) / (w.y1 - w.y0) * ny);
    if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
    grid[a][b] = std::max(grid[a][b], PLFLT(t[i]));
  }
  std::vector<const PLFLT*> rows;
  for (const auto& col : grid) rows.push_back(col.data());
  pls.imagefr(rows.data(), nx, ny, w.x0, w.x1, w.y0, w.y1, 0.0, 1.0, 0.0, 1.0, nullptr, nullptr);
}

void colour_bar(plstream& pls, const SnapshotStyle& s) {
  PLFLT w = 0, h = 0;
  PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
  const char* labels[] = {s.colorbar_label.c_str()};
  const char* axis_opts[] = {"bcvtm"};
  PLFLT ticks[] = {0.0};
  PLINT sub_ticks[] = {0};
  PLINT n_values[] = {2};
  PLFLT range[] = {s.vmin * s.value_scale, s.vmax * s.value_scale};
  const PLFLT* values[] = {range};
  pls.col0(kInk);
  pls.colorbar(&w, &h, PL_COLORBAR_GRADIENT | PL_COLORBAR_CAP_LOW | PL_COLORBAR_CAP_HIGH,
               PL_POSITION_RIGHT | PL_POSITION_VIEWPORT | PL_POSITION_OUTSIDE, 0.03, 0.0, 0.035, 0.8, 0, kInk,
               1, 0.0, 1.0, 0, 0.0, 1, label_opts, labels, 1, axis_opts, ticks, sub_ticks, n_values, values);
}

}  // namespace

SnapshotFrame snapshot_frame(const std::vector<Eigen::Vector3d>& x) {
  const Extent e = frame_extent(x);
  return {e.w.x0, e.w.x1, e.w.y0, e.w.y1, e.outside};
}

void plot_snapshot(const std::filesystem::path& png, const std::vector<Eigen::Vector3d>& x,
                   const std::vector<double>& value, const SnapshotStyle& s) {
  if (value.size() != x.size()) throw std::invalid_argument("plot_snapshot: one value per particle");
  if (!(s.vmax > s.vmin)) throw std::invalid_argument("plot_snapshot: vmax must exceed vmin");
  const Extent e = frame_extent(x);
  auto pls = open_png(png, s.width, page_height(e, s, 0.78));
  const double r = disc_radius(x, s);
  const Window w = draw_frame(*pls, e, r, s, 0.78);
  if (use_raster(*pls, w, r, s)) {
    std::vector<double> t(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double u = (value[i] - s.vmin) / (s.vmax - s.vmin);
      t[i] = std::isfinite(u) ? std::clamp(u, 0.0, 1.0) : 0.0;
    }
    raster(*pls, w, x, t, s);
    colour_bar(*pls, s);
    return;
  }
  // Draw low values first so damaged / fast / stressed particles stay visible on top.
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  const auto t_of = [&](std::size_t i) {
    const double t = (value[i] - s.vmin) / (s.vmax - s.vmin);
    return std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t_of(a) < t_of(b); });
  int level = -1;
  for (std::size_t i : order) {
    const int l = int(t_of(i) * (kColourLevels - 1) + 0.5);
    if (l != level) pls->col1(double(l) / (kColourLevels - 1)), level = l;
    disc(*pls, x[i].x() * s.length_scale, x[i].y() * s.length_scale, r * s.length_scale);
  }
  colour_bar(*pls, s);
}

namespace {

void discs_by_label(plstream& pls, const std::vector<Eigen::Vector3d>& x, const std::vector<int>& label,
                    double r, const SnapshotStyle& s) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return label[a] < label[b]; });
  int colour = -1;
  for (std::size_t i : order) {
    const int c = label[i] < 0 ? kGrey : series_colour(label[i]);
    if (c != colour) pls.col0(c), colour = c;
    disc(pls, x[i].x() * s.length_scale, x[i].y() * s.length_scale, r * s.length_scale);
  }
}

// cmap1 becomes the categorical palette (position k / kSeriesColours = colour k, 1 = grey);
// debris is painted first so fragments win a shared pixel.
void raster_by_label(plstream& pls, const Window& w, const std::vector<Eigen::Vector3d>& x,
                     const std::vector<int>& label, const SnapshotStyle& s) {
  std::vector<PLINT> red, green, blue;
  for (int k = 0; k <= kSeriesColours; ++k) {
    PLINT rr, gg, bb;
    pls.gcol0(k < kSeriesColours ? kFirstSeries + k : kGrey, rr, gg, bb);
    red.push_back(rr), green.push_back(gg), blue.push_back(bb);
  }
  pls.scmap1(red.data(), green.data(), blue.data(), kSeriesColours + 1);
  for (const bool debris : {true, false}) {
    std::vector<Eigen::Vector3d> px;
    std::vector<double> t;
    for (std::size_t i = 0; i < x.size(); ++i)
      if ((label[i] < 0) == debris) {
        px.push_back(x[i]);
        t.push_back(debris ? 1.0 : double(series_colour(label[i]) - kFirstSeries) / kSeriesColours);
      }
    raster(pls, w, px, t, s);
  }
}

// The largest fragments (labels are ordered by size) and the debris colour.
void label_legend(plstream& pls, const std::vector<int>& label) {
  const int max_label = label.empty() ? -1 : *std::max_element(label.begin(), label.end());
  const int shown = std::min(max_label + 1, kSeriesColours);
  std::vector<std::string> text;
  std::vector<PLINT> opt, text_colours, box_colours, patterns;
  std::vector<PLFLT> scales, widths;
  for (int k = 0; k <= shown; ++k) {
    const bool debris = k == shown;
    text.push_back(debris ? "debris" : (k == 0 ? "fragment 0 (largest)" : "fragment " + std::to_string(k)));
    box_colours.push_back(debris ? kGrey : series_colour(k));
  }
  if (max_label + 1 > kSeriesColours)
    text.insert(text.end() - 1, "(colours repeat)"), box_colours.insert(box_colours.end() - 1, 0);
  const int n = int(text.size());
  opt.assign(n, PL_LEGEND_COLOR_BOX);
  text_colours.assign(n, kInk);
  patterns.assign(n, 0);
  scales.assign(n, 0.8);
  widths.assign(n, 1.0);
  std::vector<const char*> ctext;
  for (const auto& t : text) ctext.push_back(t.c_str());
  PLFLT lw = 0, lh = 0;
  pls.col0(kInk);
  pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.03, 0.0, 0.04, 0, kInk, 1, 0,
             0, n, opt.data(), 0.6, 0.8, 2.0, 0.0, text_colours.data(), ctext.data(), box_colours.data(),
             patterns.data(), scales.data(), widths.data(), nullptr, nullptr, nullptr, nullptr, nullptr,
             nullptr, nullptr);
}

}  // namespace

void plot_snapshot_labels(const std::filesystem::path& png, const std::vector<Eigen::Vector3d>& x,
                          const std::vector<int>& label, const SnapshotStyle& s) {
  if (label.size() != x.size()) throw std::invalid_argument("plot_snapshot_labels: one label per particle");
  const Extent e = frame_extent(x);
  auto pls = open_png(png, s.width, page_height(e, s, 0.70));
  const double r = disc_radius(x, s);
  const Window w = draw_frame(*pls, e, r, s, 0.70);
  if (use_raster(*pls, w, r, s))
    raster_by_label(*pls, w, x, label, s);
  else
    discs_by_label(*pls, x, label, r, s);
  label_legend(*pls, label);
}

}  // namespace analysis::plot
