// The accuracy of the hub's recognition on a set of labelled images that our
// renderer did not make: real photographs (a folder with labels.csv and
// images/, as ../shared/realdev holds them). Each image is hovered before a
// navigator as the element would see it, five frames in a row, and the hub it
// tracks at the last is compared with the label. Prints, by condition, the
// images, how many gave a hub, how many within 10 px, and the median and 95th
// percentile of the error where one was given; the even rows (the half to tune
// on) and the odd rows (the half to check on) apart.
//
//   turbinenav-accuracy --set DIR [--hfov DEG] [--floor FRACTION] [--list]
//
// Exit status 0, or 3 when the share within 10 px is below --floor, 1 on an error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "turbinenav/nav/navigator.hpp"
#include "turbinenav/video/chroma.hpp"

using namespace turbinenav;

namespace {

struct Label {
  int row = 0;  // from 0, in the file's order
  std::string file, view;
  double hub_x = NAN, hub_y = NAN;
  int turbines = 1;
};

// The CSV's cells, a quoted cell's commas kept.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

// labels.csv: file, width, height, hub_x, hub_y, hub_r_px, tower_visible, turbines_in_view, view.
bool read_labels(const std::string& path, std::vector<Label>& labels) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return false;
  const std::vector<std::string> header = cells(line);
  auto column = [&](const char* name) {
    return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const int file = column("file"), x = column("hub_x"), y = column("hub_y"), view = column("view"),
            turbines = column("turbines_in_view");
  const int need = std::max({file, x, y, view, turbines});
  if (need >= static_cast<int>(header.size())) return false;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = cells(line);
    if (static_cast<int>(c.size()) <= need) continue;
    Label l;
    l.row = static_cast<int>(labels.size());
    l.file = c[file];
    l.hub_x = std::atof(c[x].c_str());
    l.hub_y = std::atof(c[y].c_str());
    l.view = c[view];
    l.turbines = std::atoi(c[turbines].c_str());
    labels.push_back(l);
  }
  return !labels.empty();
}

// The hub the navigator tracks after `frames` frames of `bgr` at 10 Hz, NaN if none; why the
// last frame's recognition found none in `failure`.
cv::Point2d hover(const cv::Mat& bgr, double hfov_deg, int frames, const char*& failure) {
  Navigator navigator;
  cv::Mat grey, chroma, scratch;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const Intrinsics camera = Intrinsics::from_hfov(bgr.cols, bgr.rows, hfov_deg);
  const ChromaSource colour = [&]() -> const cv::Mat& {
    if (chroma.empty()) chroma_from_bgr(bgr, chroma, scratch);
    return chroma;
  };
  NavFrame f;
  for (int i = 0; i < frames; ++i)
    f = navigator.process(grey, 0.1 * i, 0.0, 0.0, camera, 0.0, colour);
  failure = to_string(navigator.detection().failure);
  if (!f.tracking()) return {NAN, NAN};
  return {f.hub.x(), f.hub.y()};
}

struct Row {
  std::vector<double> errors;  // infinite where no hub was given
  int within = 0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

void print(const std::map<std::string, Row>& rows, const std::vector<std::string>& order) {
  std::printf("%-20s %6s %10s %13s %14s %11s\n", "condition", "images", "hub given", "within 10 px",
              "median error", "p95 error");
  for (const std::string& name : order) {
    const auto it = rows.find(name);
    if (it == rows.end()) continue;
    const Row& r = it->second;
    const int n = static_cast<int>(r.errors.size());
    std::vector<double> given;
    for (const double e : r.errors)
      if (std::isfinite(e)) given.push_back(e);
    std::printf("%-20s %6d %10zu %6d (%3.0f%%) %11.1f px %8.1f px\n", name.c_str(), n, given.size(),
                r.within, 100.0 * r.within / std::max(n, 1), quantile(given, 0.5),
                quantile(given, 0.95));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string set;
  double hfov_deg = 60.0, floor = 0.0;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--list") {
      list = true;
    } else if (i + 1 < argc && a == "--set") {
      set = argv[++i];
    } else if (i + 1 < argc && a == "--hfov") {
      hfov_deg = std::atof(argv[++i]);
    } else if (i + 1 < argc && a == "--floor") {
      floor = std::atof(argv[++i]);
    } else {
      set.clear();
      break;
    }
  }
  std::vector<Label> labels;
  if (set.empty() || !read_labels(set + "/labels.csv", labels)) {
    std::fprintf(stderr,
                 "usage: %s --set DIR [--hfov DEG] [--floor FRACTION] [--list]\n"
                 "DIR holds labels.csv (file, hub_x, hub_y, turbines_in_view, view) and images/\n",
                 argv[0]);
    return set.empty() ? 2 : 1;
  }
  std::map<std::string, Row> rows;
  std::vector<std::string> order = {"all", "tune half (even)", "check half (odd)", "one turbine",
                                    "several turbines"};
  auto add = [&](const std::string& name, double error) {
    if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
    rows[name].errors.push_back(error);
    rows[name].within += error <= 10.0;
  };
  for (const Label& l : labels) {
    const cv::Mat bgr = cv::imread(set + "/images/" + l.file, cv::IMREAD_COLOR);
    if (bgr.empty()) {
      std::fprintf(stderr, "cannot read %s/images/%s\n", set.c_str(), l.file.c_str());
      return 1;
    }
    const char* failure = "";
    const cv::Point2d hub = hover(bgr, hfov_deg, 5, failure);
    const double error =
        std::isfinite(hub.x) ? std::hypot(hub.x - l.hub_x, hub.y - l.hub_y) : INFINITY;
    if (list)
      std::printf("%-16s %-8s %2d turbines: %s %.1f px (%s)\n", l.file.c_str(), l.view.c_str(),
                  l.turbines, std::isfinite(error) ? "hub" : "none", error, failure);
    const std::string source = l.file.substr(0, l.file.find('_'));
    for (const std::string& name :
         {std::string("all"), std::string(l.row % 2 ? "check half (odd)" : "tune half (even)"),
          std::string(l.turbines > 1 ? "several turbines" : "one turbine"), "view " + l.view,
          "source " + source})
      add(name, error);
  }
  print(rows, order);
  const Row& all = rows["all"];
  const double share = static_cast<double>(all.within) / all.errors.size();
  std::printf("real photographs: hub within 10 px on %d of %zu (%.0f %%)\n", all.within,
              all.errors.size(), 100.0 * share);
  return share + 1e-9 < floor ? 3 : 0;
}
