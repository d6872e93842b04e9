// The filmstrip: the robot seen from the side (world x right, z up) every k frames.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/svg_plot.hpp"
#include "selfmodel/experiment/view_page.hpp"

namespace selfmodel {

namespace {

using Point = Eigen::Vector2d;  // (x, z), m

Eigen::Isometry3d iso(const Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.orientation[3], p.orientation[0], p.orientation[1], p.orientation[2])
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position[0], p.position[1], p.position[2]);
  return t;
}

// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Point> hull2d(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Point> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Point& o, const Point& a, const Point& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The side-view outline of one shape on a link at world pose `link`, and its mean depth (y).
std::vector<Point> outline(const LinkShape& s, const Eigen::Isometry3d& link, double& depth) {
  const Eigen::Isometry3d f = link * iso(s.origin);
  std::vector<Eigen::Vector3d> pts;
  auto circle = [&](const Eigen::Vector3d& c, double r) {  // a sphere's silhouette
    for (int i = 0; i < 24; ++i) {
      const double a = 2 * M_PI * i / 24;
      pts.push_back(c + Eigen::Vector3d(r * std::cos(a), 0, r * std::sin(a)));
    }
  };
  switch (s.kind) {
    case LinkShape::Kind::kSphere: circle(f.translation(), s.radius); break;
    case LinkShape::Kind::kCapsule:
      circle(f * Eigen::Vector3d(0, 0, -0.5 * s.length), s.radius);
      circle(f * Eigen::Vector3d(0, 0, 0.5 * s.length), s.radius);
      break;
    case LinkShape::Kind::kCylinder:
      for (int i = 0; i < 16; ++i) {
        const double a = 2 * M_PI * i / 16;
        for (double e : {-0.5, 0.5}) pts.push_back(f * Eigen::Vector3d(s.radius * std::cos(a), s.radius * std::sin(a), e * s.length));
      }
      break;
    case LinkShape::Kind::kBox:
      for (int i = 0; i < 8; ++i)
        pts.push_back(f * Eigen::Vector3d((i & 1 ? 1 : -1) * s.half_extents[0], (i & 2 ? 1 : -1) * s.half_extents[1],
                                          (i & 4 ? 1 : -1) * s.half_extents[2]));
      break;
    case LinkShape::Kind::kMesh:
      for (const auto& v : s.vertices) pts.push_back(f * Eigen::Vector3d(v[0], v[1], v[2]));
      break;
  }
  depth = 0.0;
  std::vector<Point> flat;
  for (const auto& p : pts) {
    flat.emplace_back(p.x(), p.z());
    depth += p.y() / static_cast<double>(pts.size());
  }
  return hull2d(flat);
}

struct Drawn {
  std::vector<Point> poly;
  double depth;
};

// One row of the strip: a track's outlines per sampled frame, relative to its torso x there.
struct Row {
  const ViewTrack* track;
  std::vector<std::vector<Drawn>> panels;
  std::vector<double> torso_x;  // per panel, m
};

std::string format_m(double x, bool sign = false) {
  char b[32];
  std::snprintf(b, sizeof b, sign ? "%+.2f" : "%.2f", std::abs(x) < 0.005 ? 0.0 : x);
  return b;
}

std::string row_header(const ViewTrack& t, std::size_t frames) {
  const double x0 = t.torso.front()[0], x1 = t.torso.back()[0];
  std::string h = t.label + ": torso x " + format_m(x0) + " to " + format_m(x1) + " m (" + format_m(x1 - x0, true) +
                  " m in " + std::to_string(t.frames.size() - 1) + " steps), torso z ";
  double lo = t.torso.front()[2], hi = lo;
  for (const auto& p : t.torso) lo = std::min(lo, p[2]), hi = std::max(hi, p[2]);
  h += format_m(lo) + " to " + format_m(hi) + " m";
  if (t.frames.size() < frames) h += ", ended at step " + std::to_string(t.frames.size() - 1);
  return h;
}

}  // namespace

void FilmstripOptions::validate() const {
  if (every < 1) throw ConfigError("filmstrip.every (--filmstrip-every): expected an integer >= 1, found " + std::to_string(every));
  if (episode < 0) throw ConfigError("filmstrip.episode (--filmstrip-episode): expected an integer >= 0, found " + std::to_string(episode));
  if (decimals < 0 || decimals > 3)
    throw ConfigError("filmstrip.decimals (--filmstrip-decimals): expected an integer in [0, 3], found " + std::to_string(decimals));
}

std::string filmstrip_svg(const ViewScene& scene, const FilmstripOptions& options) {
  options.validate();
  std::vector<Row> rows;
  std::vector<int> episodes;
  for (const ViewTrack& t : scene.tracks) {
    if (!t.frames.empty() && std::find(episodes.begin(), episodes.end(), t.episode) == episodes.end())
      episodes.push_back(t.episode);
    if (t.episode == options.episode && !t.frames.empty() && t.torso.size() == t.frames.size()) rows.push_back({&t, {}, {}});
  }
  if (rows.empty()) {
    std::string found;
    for (int e : episodes) found += (found.empty() ? "" : ", ") + std::to_string(e);
    throw ConfigError("filmstrip (--filmstrip-episode): expected tracks of episode " + std::to_string(options.episode) + ", found " +
                      (found.empty() ? std::string("no track") : "episodes " + found));
  }
  std::size_t frames = 0;
  for (const Row& r : rows) frames = std::max(frames, r.track->frames.size());
  std::vector<std::size_t> sampled;
  for (std::size_t k = 0; k < frames; k += static_cast<std::size_t>(options.every)) sampled.push_back(k);
  if (sampled.back() != frames - 1) sampled.push_back(frames - 1);
  double half_w = 0.3, top = 0.5, bottom = 0.0;  // extent of every panel, m
  for (Row& r : rows) {
    const ViewTrack& t = *r.track;
    for (std::size_t k : sampled) {
      const std::size_t f = std::min(k, t.frames.size() - 1);  // an ended track holds its last frame
      const double cx = t.torso[f][0];
      r.torso_x.push_back(cx);
      std::vector<Drawn> d;
      for (std::size_t l = 0; l < t.frames[f].size() && l < scene.shapes.size(); ++l)
        for (const LinkShape& s : scene.shapes[l]) {
          Drawn x{{}, 0.0};
          x.poly = outline(s, iso(t.frames[f][l]), x.depth);
          for (Point& p : x.poly) {
            p.x() -= cx;
            half_w = std::max(half_w, std::abs(p.x()));
            top = std::max(top, p.y());
            bottom = std::min(bottom, p.y());
          }
          d.push_back(std::move(x));
        }
      std::stable_sort(d.begin(), d.end(), [](const Drawn& a, const Drawn& b) { return a.depth > b.depth; });
      r.panels.push_back(std::move(d));
    }
  }
  const double margin = 0.1, scale = 200.0 / (top - bottom + 2 * margin);  // px per m
  const double pw = (2 * half_w + 2 * margin) * scale, ph = (top - bottom + 2 * margin) * scale;
  const double head = 30, row_head = 18, row_foot = 16, foot = 20, row_h = row_head + ph + row_foot;
  const bool any_imagined = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.track->imagined; });
  const std::string title = scene.title + ": side view every " + std::to_string(options.every) + " steps, episode " +
                            std::to_string(options.episode) + (any_imagined ? " (solid: real, dashed blue: imagined)" : "");
  double width = std::max(pw * static_cast<double>(sampled.size()), 16 + svg_text_width(title, 14));
  for (const Row& r : rows) width = std::max(width, 16 + svg_text_width(row_header(*r.track, frames), 12));
  const double height = head + row_h * static_cast<double>(rows.size()) + foot;
  std::ostringstream o;
  o << std::fixed << std::setprecision(options.decimals);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 "
    << width << ' ' << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n<text x=\"8\" y=\"19\" font-size=\"14\">"
    << xml_escape(title) << "</text>\n";
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const Row& r = rows[j];
    const double y0 = head + row_h * static_cast<double>(j);
    o << "<text x=\"8\" y=\"" << y0 + 13 << "\" font-weight=\"bold\">" << xml_escape(row_header(*r.track, frames))
      << "</text>\n";
    auto Y = [&](double z) { return y0 + row_head + (top + margin - z) * scale; };
    for (std::size_t i = 0; i < r.panels.size(); ++i) {
      const double x0 = pw * static_cast<double>(i);
      auto X = [&](double x) { return x0 + (x + half_w + margin) * scale; };
      o << "<line x1=\"" << x0 << "\" y1=\"" << Y(0) << "\" x2=\"" << x0 + pw << "\" y2=\"" << Y(0) << "\" stroke=\"#888\"/>\n";
      if (i > 0)
        o << "<line x1=\"" << x0 << "\" y1=\"" << y0 + row_head << "\" x2=\"" << x0 << "\" y2=\"" << y0 + row_head + ph
          << "\" stroke=\"#ddd\"/>\n";
      for (const Drawn& d : r.panels[i]) {
        o << "<polygon points=\"";
        for (std::size_t p = 0; p < d.poly.size(); ++p) o << (p ? " " : "") << X(d.poly[p].x()) << ',' << Y(d.poly[p].y());
        o << (r.track->imagined ? "\" fill=\"#40b8e8\" fill-opacity=\"0.3\" stroke=\"#1f77b4\" stroke-dasharray=\"3,2\"/>\n"
                                : "\" fill=\"#e07020\" fill-opacity=\"0.85\" stroke=\"#5a2a08\" stroke-width=\"0.8\"/>\n");
      }
      o << "<text x=\"" << x0 + pw / 2 << "\" y=\"" << y0 + row_head + ph + 12
        << "\" text-anchor=\"middle\" fill=\"#555\">x = " << format_m(r.torso_x[i]) << " m</text>\n";
    }
  }
  const double ys = head + row_h * static_cast<double>(rows.size()) + 14;
  for (std::size_t i = 0; i < sampled.size(); ++i)
    o << "<text x=\"" << pw * (static_cast<double>(i) + 0.5) << "\" y=\"" << ys << "\" text-anchor=\"middle\">step "
      << sampled[i] << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

void write_filmstrip_svg(const std::filesystem::path& path, const ViewScene& scene, const FilmstripOptions& options) {
  write_atomic(path, filmstrip_svg(scene, options));
}

}  // namespace selfmodel
