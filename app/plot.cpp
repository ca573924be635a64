#include "plot.hpp"

#include "gyrorig/renders_gl/png.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gyrorig::app::plot {

namespace fs = std::filesystem;

std::mutex& plplot_mutex() {
  static std::mutex m;
  return m;
}

std::unique_ptr<plstream> open_png(const fs::path& tmp, int sub_rows) {
  auto pls = std::make_unique<plstream>();
  pls->sdev("pngcairo");
  pls->sfnam(tmp.c_str());
  pls->setopt("geometry", sub_rows > 1 ? "1200x1000" : "1200x800");
  pls->scmap0n(16);
  pls->scol0(kBackground, 255, 255, 255);
  pls->scol0(kInk, 0, 0, 0);
  pls->scol0(kBlue, 31, 119, 180);
  pls->scol0(kRed, 214, 39, 40);
  pls->scol0(kGreen, 44, 160, 44);
  pls->scol0(kOrange, 230, 120, 0);
  pls->scol0(kGrey, 150, 150, 150);
  pls->scol0(kPurple, 120, 60, 170);
  if (sub_rows > 1) pls->ssub(1, sub_rows);
  pls->init();
  // Up to 8 digits before PLplot moves a common exponent to the axis end (Kc labels like
  // -0.835 read better in full).
  pls->sxax(8, 0);
  pls->syax(8, 0);
  pls->schr(0.0, 1.25);
  pls->width(1.5);
  return pls;
}

// Axes box with labels, drawn in ink.
namespace {

// x_step 0: PLplot's own ticks, numbered; above 0: a tick every x_step, unnumbered (the caller
// labels them).
void framed(plstream& pls, double x0, double x1, double y0, double y1, const char* xl,
            const char* yl, const char* title, bool log_y, double x_step = 0.0) {
  pls.adv(0);
  pls.vsta();
  pls.wind(x0, x1, y0, y1);
  pls.col0(kGrey);
  pls.width(0.5);
  const int x_sub = x_step > 0.0 ? 1 : 0;
  pls.box("g", x_step, x_sub, log_y ? "gl" : "g", 0.0, 0);  // light grid
  pls.width(1.5);
  pls.col0(kInk);
  // f: fixed-point labels; l: the y window is log10 of the values, labelled in decades.
  pls.box(x_step > 0.0 ? "bcst" : "bcnstf", x_step, x_sub, log_y ? "bcnstlvf" : "bcnstvf", 0.0, 0);
  pls.lab(xl, yl, title);
}

}  // namespace

void frame(plstream& pls, double x0, double x1, double y0, double y1, const char* xl,
           const char* yl, const char* title) {
  framed(pls, x0, x1, y0, y1, xl, yl, title, false);
}

void frame_log_y(plstream& pls, double x0, double x1, double log_y0, double log_y1, const char* xl,
                 const char* yl, const char* title) {
  framed(pls, x0, x1, log_y0, log_y1, xl, yl, title, true);
}

void frame_choices(plstream& pls, double x0, double x1, double y0, double y1,
                   const std::vector<std::string>& choices, const char* xl, const char* yl,
                   const char* title) {
  framed(pls, x0, x1, y0, y1, xl, yl, title, false, 1.0);
  for (std::size_t c = 0; c < choices.size(); ++c) {
    const double at = (static_cast<double>(c) - x0) / (x1 - x0);
    pls.mtex("b", 1.5, at, 0.5, choices[c].c_str());
  }
}

// A line of annotation inside the top-left corner (or, with bottom_right, the bottom-right
// one), in a smaller font; the plots leave headroom for it.
void note(plstream& pls, int colour, double line, const std::string& text, bool bottom_right) {
  pls.col0(colour);
  pls.schr(0.0, 0.95);
  if (bottom_right) {
    pls.mtex("b", -(line * 1.5 + 1.0), 0.98, 1.0, text.c_str());
  } else {
    pls.mtex("t", -(line * 1.5 + 1.5), 0.02, 0.0, text.c_str());
  }
  pls.schr(0.0, 1.25);
}

// The data range with 5 % margins, and `headroom` (a fraction of the span) on top for notes.
Range padded(double lo, double hi, double headroom) {
  if (!(hi > lo)) {
    lo -= 1.0;
    hi += 1.0;
  }
  const double d = (hi - lo) * 0.05;
  return {lo - d, hi + d + (hi - lo) * headroom};
}

std::string fmt(const char* f, double v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

FigureFile::FigureFile(fs::path path) : path_(std::move(path)) {
  tmp_ = path_.string() + ".tmp." + std::to_string(static_cast<long>(::getpid())) + ".png";
  // PLplot ends the process when it cannot open its file: find out first, and throw.
  std::FILE* f = std::fopen(tmp_.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + tmp_.string() + ": " + std::strerror(errno));
  std::fclose(f);
}

FigureFile::~FigureFile() {
  std::error_code ec;
  fs::remove(tmp_, ec);  // still there only if the figure failed
}

namespace {

// Why PLplot's file came out short, as far as the system shows it: the file size limit
// reached (EFBIG) or no space left (ENOSPC); "" when neither shows.
std::string short_file_reason(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  struct rlimit limit {};
  if (!ec && ::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size >= limit.rlim_cur)
    return std::string(std::strerror(EFBIG)) + " (the file size limit, ulimit -f, is " +
           std::to_string(limit.rlim_cur) + " bytes): ";
  const auto space = fs::space(file.parent_path(), ec);
  if (!ec && space.available == 0) return std::string(std::strerror(ENOSPC)) + ": ";
  return "";
}

}  // namespace

fs::path FigureFile::commit() {
  // PLplot reports no write errors (a full disk leaves a truncated PNG): read the figure back
  // whole before it gets its name.
  try {
    renders::read_png(tmp_);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write " + path_.string() + ": " + short_file_reason(tmp_) +
                             "the figure came out unreadable: " + e.what());
  }
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error("cannot write " + path_.string() + ": " + ec.message());
  return path_;
}

}  // namespace gyrorig::app::plot
