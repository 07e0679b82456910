#include "analysis/plot/canvas.hpp"

#include <array>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace analysis::plot {
namespace {

struct Rgb {
  int r, g, b;
};
// Categorical colours (Tableau 10): distinct for neighbouring fragments and overlaid curves.
constexpr std::array<Rgb, kSeriesColours> kSeries{{{31, 119, 180},
                                                   {255, 127, 14},
                                                   {44, 160, 44},
                                                   {214, 39, 40},
                                                   {148, 103, 189},
                                                   {140, 86, 75},
                                                   {227, 119, 194},
                                                   {127, 127, 127},
                                                   {188, 189, 34},
                                                   {23, 190, 207}}};

void set_palettes(plstream& pls) {
  pls.scmap0n(kGrey + 2);
  pls.scol0(0, 255, 255, 255);
  pls.scol0(kInk, 0, 0, 0);
  for (int k = 0; k < kSeriesColours; ++k)
    pls.scol0(kFirstSeries + k, kSeries[k].r, kSeries[k].g, kSeries[k].b);
  pls.scol0(kGrey, 200, 200, 200);
  // Jet-like scale in RGB: dark blue, blue, cyan, yellow, red, dark red.
  PLFLT pos[] = {0.0, 0.15, 0.4, 0.6, 0.85, 1.0};
  PLFLT r[] = {0.0, 0.0, 0.0, 1.0, 1.0, 0.5};
  PLFLT g[] = {0.0, 0.2, 1.0, 1.0, 0.0, 0.0};
  PLFLT b[] = {0.5, 1.0, 1.0, 0.0, 0.0, 0.0};
  pls.scmap1n(256);
  pls.scmap1l(true, 6, pos, r, g, b, nullptr);
}

}  // namespace

std::unique_ptr<plstream> open_png(const std::filesystem::path& png, int width, int height) {
  {
    std::ofstream probe(png, std::ios::binary);  // PLplot exits the process on open failure
    if (!probe)
      throw std::filesystem::filesystem_error("cannot write the plot", png,
                                              std::error_code(errno, std::generic_category()));
  }
  auto pls = std::make_unique<plstream>();
  pls->sdev("pngcairo");
  pls->sfnam(png.string().c_str());
  pls->spage(0.0, 0.0, width, height, 0, 0);
  pls->scolbg(255, 255, 255);
  set_palettes(*pls);
  pls->init();
  pls->schr(0.0, 1.1);
  pls->col0(kInk);
  return pls;
}

}  // namespace analysis::plot
