#include "plots/gnuplot.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <future>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include "common/format.h"
#include "io/atomic_file.h"
#include "process/child_process.h"
#include "process/program_path.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

std::string preamble(const std::string& name, const std::string& output, int width, int height) {
  std::string s;
  s += "# " + name + ".gp: written by debrisbox " + std::string(kVersion) +
       ". Restyle and redraw with: cd plots && gnuplot " + name + ".gp\n";
  // noenhanced: scene and column names have underscores, which enhanced text would subscript.
  s += "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
       " noenhanced font 'Sans,11'\n";
  s += "set output " + gnuplot::quote(output) + "\n";
  s += "set encoding utf8\n";
  s += "set datafile separator ','\n";
  s += "set datafile commentschars '#'  # the provenance line; the header names the columns below\n";
  s += "set grid\n";
  return s;
}

// Removes the named files on every exit path of render_gnuplot.
class TempFiles {
 public:
  void add(fs::path p) { paths_.push_back(std::move(p)); }
  ~TempFiles() {
    std::error_code ec;
    for (const fs::path& p : paths_) fs::remove(p, ec);
  }

 private:
  std::vector<fs::path> paths_;
};

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
}

// The files of one drawing, in the plots folder. Every temporary name is `.NAME.tmp.PID`, as everywhere
// in debrisbox, so that what a killed run leaves is recognised and cleared by the next run into the
// folder (app/run/output_folder.h).
struct GnuplotFiles {
  fs::path dir, script, png;
  std::string temp_png, temp_script, log;  // names in dir
};

GnuplotFiles gnuplot_files(const std::string& plots_dir, const std::string& name) {
  const std::string pid = std::to_string(::getpid());
  GnuplotFiles f;
  f.dir = fs::path(plots_dir);
  f.script = f.dir / (name + ".gp");
  f.png = f.dir / (name + ".png");
  f.temp_png = "." + name + ".png.tmp." + pid;
  f.temp_script = "." + name + ".gp.run.tmp." + pid;
  f.log = "." + name + ".log.tmp." + pid;
  return f;
}

constexpr const char* kNotOnPath = "not found on PATH";

// Why gnuplot failed (how it ended, or why it could not be started), empty when it succeeded; what it printed
// is left in the log file. It runs in the plots folder, where the scripts name their data files from.
std::string run_gnuplot(const GnuplotFiles& f) {
  const std::optional<fs::path> gnuplot = find_on_path("gnuplot");
  if (!gnuplot) return kNotOnPath;
  SpawnOptions streams;
  streams.stdout_to = OutputSink::to_file(f.dir / f.log);
  streams.stderr_to = OutputSink::same_as_stdout();
  streams.working_dir = f.dir;
  try {
    const ChildExit how = spawn(*gnuplot, {f.temp_script}, streams).wait();
    return how.success() ? std::string() : how.describe();
  } catch (const SpawnError& e) {
    return e.what();
  }
}

// What gnuplot said, pointing into the user's script rather than the temporary copy it ran, trimmed,
// and cut to its last 2000 characters.
std::string gnuplot_messages(const GnuplotFiles& f, const std::string& name) {
  std::string messages;
  std::error_code ec;
  if (fs::exists(f.dir / f.log, ec)) messages = read_file(f.dir / f.log);
  replace_all(messages, f.temp_script, name + ".gp");
  const std::size_t first = messages.find_first_not_of("\n ");
  messages = first == std::string::npos ? std::string() : messages.substr(first);
  while (!messages.empty() && (messages.back() == '\n' || messages.back() == ' ')) messages.pop_back();
  if (messages.size() > 2000) messages = "..." + messages.substr(messages.size() - 2000);
  return messages;
}

// Throws unless gnuplot succeeded and drew something; then moves the PNG into place.
void finish_png(const GnuplotFiles& f, const std::string& failure, const std::string& messages) {
  if (!failure.empty()) {
    std::string what = "gnuplot failed on " + f.script.string() + " (" + failure + ")";
    if (!messages.empty()) what += ":\n" + messages;
    if (failure == kNotOnPath) what += "\n(is gnuplot installed and on PATH?)";
    throw std::runtime_error(what);
  }
  std::error_code ec;
  if (!fs::exists(f.dir / f.temp_png, ec) || fs::file_size(f.dir / f.temp_png, ec) == 0) {
    throw std::runtime_error("gnuplot drew nothing from " + f.script.string() +
                             (messages.empty() ? std::string() : ":\n" + messages));
  }
  fs::rename(f.dir / f.temp_png, f.png, ec);
  if (ec) throw std::runtime_error("cannot move the plot into place as " + f.png.string() + ": " + ec.message());
}

}  // namespace

void check_plot_size(int width, int height) {
  if (width < 16 || width > 20000 || height < 16 || height > 20000) {
    throw std::invalid_argument("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 16..20000 pixels");
  }
}

PlotResult render_gnuplot(const std::string& plots_dir, const std::string& name, const std::string& body,
                          int width, int height) {
  check_plot_size(width, height);
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.') {
    throw std::invalid_argument("plot name '" + name + "' must be a plain file name");
  }
  const GnuplotFiles f = gnuplot_files(plots_dir, name);
  // The user's script outputs <name>.png; gnuplot runs a copy that differs only in its output line
  // (so gnuplot's line numbers match the user's script) and draws into a temp file, because gnuplot
  // creates the output when the script starts and would leave an empty or partial PNG on failure.
  write_file_atomically(f.script, preamble(name, name + ".png", width, height) + body);
  TempFiles temps;
  temps.add(f.dir / f.temp_png);
  temps.add(f.dir / f.temp_script);
  temps.add(f.dir / f.log);
  write_file_atomically(f.dir / f.temp_script, preamble(name, f.temp_png, width, height) + body);
  const std::string failure = run_gnuplot(f);
  finish_png(f, failure, gnuplot_messages(f, name));
  return PlotResult{name, f.png.string(), f.script.string()};
}

// One gnuplot process per figure (each mostly waits for its own start-up: 80 ms of a 4-figure run's
// 320 ms, one at a time).
std::vector<PlotResult> render_gnuplot_all(const fs::path& plots_dir, const std::vector<GnuplotFigure>& figures,
                                           int width, int height) {
  const std::size_t batch = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::future<PlotResult>> pending;
  std::vector<PlotResult> out;
  std::exception_ptr first_error;
  for (std::size_t start = 0; start < figures.size(); start += batch) {
    pending.clear();
    for (std::size_t i = start; i < std::min(figures.size(), start + batch); ++i) {
      pending.push_back(std::async(std::launch::async, [&, i] {
        return render_gnuplot(plots_dir.string(), figures[i].name, figures[i].body, width, height);
      }));
    }
    for (auto& p : pending) {
      try {
        out.push_back(p.get());
      } catch (...) {
        if (!first_error) first_error = std::current_exception();
      }
    }
  }
  if (first_error) std::rethrow_exception(first_error);
  return out;
}

namespace gnuplot {

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string number(double v) { return format_finite_or(v, "%.10g", "NaN"); }

std::string data_path(const fs::path& plots_dir, const fs::path& file) {
  std::error_code ec;
  const fs::path from = fs::weakly_canonical(fs::absolute(plots_dir), ec);
  const fs::path to = fs::weakly_canonical(fs::absolute(file), ec);
  fs::path rel = to.lexically_relative(from);
  return (rel.empty() ? to : rel).generic_string();
}

// An opaque key over the curves hid the top of the deepest profile, hence the stretched range. The
// key's height is estimated from the row count at the 11 pt font (about 17 px a row) and the plot area
// (the image less about 90 px of title and axis labels).
std::string top_left_key(int rows, int height) {
  const double plot_px = std::max(100.0, height - 90.0);
  const double fraction = std::min(0.6, (17.0 * rows + 12.0) / plot_px);
  return "set key top left Left reverse box opaque\nset offsets 0, 0, graph " +
         format_double(fraction / (1.0 - fraction), "%.3f") + ", 0\n";
}

}  // namespace gnuplot

}  // namespace debrisbox
