#include "runtime/report/gnuplot.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

#include "runtime/io/write_file.h"

namespace underact::report {

namespace fs = std::filesystem;

std::string gnuplot_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gnuplot_literal(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::string_view("_^@&~{}").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

namespace {

void write_panel(std::string& s, const PlotPanel& p) {
  s += "unset arrow\nunset label\nunset logscale\nset autoscale\n";
  s += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\nset key {}\nset grid\n",
                   gnuplot_string(p.title), gnuplot_string(p.xlabel), gnuplot_string(p.ylabel),
                   p.key);
  // Panels with the legend outside share one right margin, so their time axes line up.
  s += p.key.rfind("outside", 0) == 0 ? "set rmargin at screen 0.80\n" : "set rmargin -1\n";
  for (const std::string& line : p.settings) s += line + "\n";
  for (const PlotMark& m : p.marks) {
    if (!std::isfinite(m.x)) continue;
    s += fmt::format(
        "set arrow from {0:.17g}, graph 0 to {0:.17g}, graph 1 nohead dt 2 lw 1.5 "
        "lc rgb \"#606060\"\n",
        m.x);
    s += fmt::format("set label {} at {:.17g}, graph 0.96 offset 0.6, 0 left font \",10\"\n",
                     gnuplot_string(m.label), m.x);
  }
  s += "plot ";
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const PlotSeries& c = p.series[k];
    s += fmt::format("{}{} using {}:{} with {} title {}", k ? ", \\\n     " : "",
                     gnuplot_string(c.file), c.x, c.y, c.style, gnuplot_string(c.title));
  }
  s += "\n";
}

}  // namespace

std::string gnuplot_script(const Figure& f) {
  const int rows = (static_cast<int>(f.panels.size()) + f.columns - 1) / f.columns;
  std::string s = fmt::format(
      "# {}: written by `{}`; run `gnuplot {}.gp` in this folder to redraw.\n"
      "reset\nset terminal pngcairo size {},{} enhanced font \",11\"\nset output {}\n"
      "set datafile separator comma\nset datafile columnheaders\n",
      f.name, f.source, f.name, f.width, f.height, gnuplot_string(f.name + ".png"));
  s += fmt::format("set multiplot layout {},{} title {} font \",13\"\n", rows, f.columns,
                   gnuplot_string(f.title));
  for (const PlotPanel& p : f.panels) write_panel(s, p);
  s += "unset multiplot\nunset output\n";
  return s;
}

void run_gnuplot(const fs::path& dir, const std::vector<std::string>& scripts,
                 const std::string& program) {
  const std::string exe = find_program(program);
  if (exe.empty())
    throw GnuplotMissing(
        fmt::format("'{}' was not found on PATH: the figures need gnuplot (Debian: apt-get install "
                    "gnuplot-nox)",
                    program));
  const fs::path log = dir / "gnuplot.log";
  std::vector<std::string> args{exe};
  args.insert(args.end(), scripts.begin(), scripts.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start gnuplot: fork failed");
  if (pid == 0) {  // the child: in `dir`, output to gnuplot.log, then gnuplot
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::chdir(dir.c_str()) != 0) ::_exit(126);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ifstream in(log);
  std::stringstream messages;
  messages << in.rdbuf();
  in.close();
  std::error_code ec;
  fs::remove(log, ec);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw GnuplotMissing(fmt::format("cannot run '{}'", exe));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(
        fmt::format("gnuplot failed in '{}':\n{}", dir.string(), messages.str()));
}

void draw_png(const fs::path& png, const std::function<Figure(const fs::path& dir)>& make,
              const std::string& program) {
  const fs::path parent = png.parent_path().empty() ? fs::path(".") : png.parent_path();
  const fs::path stage = parent / fmt::format(".{}.tmp-{}", png.filename().string(), ::getpid());
  std::error_code ec;
  fs::remove_all(stage, ec);
  try {
    fs::create_directories(stage);
    const Figure figure = make(stage);
    io::write_atomically(stage / (figure.name + ".gp"),
                         [&](std::ostream& f) { f << gnuplot_script(figure); });
    run_gnuplot(stage, {figure.name + ".gp"}, program);
    fs::rename(stage / (figure.name + ".png"), png);
  } catch (const fs::filesystem_error& e) {  // the folder or the rename: the file's name, why
    fs::remove_all(stage, ec);
    throw std::runtime_error(
        fmt::format("cannot write '{}': {}", png.string(), e.code().message()));
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
  }
  fs::remove_all(stage, ec);
}

}  // namespace underact::report
