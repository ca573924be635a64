#pragma once
// Shared PLplot plumbing for gyrorig's figures: a PNG page (cairo driver) with a readable
// colour map, labelled axes, corner notes, and a file that appears only when complete.
#include <plplot/plstream.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace gyrorig::app::plot {

// PLplot keeps global state: every figure is drawn under this lock.
std::mutex& plplot_mutex();

// Colour map 0: 0 is the background (white), 1 the axes and text (black); the rest dark
// enough to read on white. (PLplot's default 15 is white: never used for data.)
enum Colour {
  kBackground = 0,
  kInk = 1,
  kBlue = 2,
  kRed = 3,
  kGreen = 4,
  kOrange = 5,
  kGrey = 6,
  kPurple = 7
};

// A 1200-pixel-wide PNG page with `sub_rows` plots stacked vertically.
std::unique_ptr<plstream> open_png(const std::filesystem::path& tmp, int sub_rows);

// Axes box with a light grid and labels, drawn in ink, on the next sub-page.
void frame(plstream& pls, double x0, double x1, double y0, double y1, const char* xl,
           const char* yl, const char* title);
// The same with y on a log10 axis: y0 and y1 are log10 of the range, and the data drawn into
// it must be log10 of the values (PLplot's log axes label the decades of a linear window).
void frame_log_y(plstream& pls, double x0, double x1, double log_y0, double log_y1, const char* xl,
                 const char* yl, const char* title);
// frame() with x the index of a choice (0, 1, ...): a tick at each, labelled by the choice
// itself instead of its index.
void frame_choices(plstream& pls, double x0, double x1, double y0, double y1,
                   const std::vector<std::string>& choices, const char* xl, const char* yl,
                   const char* title);

// A line of annotation inside the top-left corner (or, with bottom_right, the bottom-right
// one), in a smaller font; the plots leave headroom for it.
void note(plstream& pls, int colour, double line, const std::string& text,
          bool bottom_right = false);

struct Range {
  double lo, hi;
};

// The data range with 5 % margins, and `headroom` (a fraction of the span) on top for notes.
Range padded(double lo, double hi, double headroom = 0.0);

// printf-style formatting of one number.
std::string fmt(const char* f, double v);

// A figure drawn under a temporary name and renamed into place when complete and readable.
// The constructor throws if the file cannot be created; the destructor removes a figure
// that was never committed.
class FigureFile {
 public:
  explicit FigureFile(std::filesystem::path path);
  ~FigureFile();
  FigureFile(const FigureFile&) = delete;
  FigureFile& operator=(const FigureFile&) = delete;
  const std::filesystem::path& tmp() const { return tmp_; }
  std::filesystem::path commit();

 private:
  std::filesystem::path path_, tmp_;
};

}  // namespace gyrorig::app::plot
