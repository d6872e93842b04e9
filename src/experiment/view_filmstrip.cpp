// The filmstrip: the robot seen from the side (world x right, z up) every k frames.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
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
  bool imagined;
};

}  // namespace

std::string filmstrip_svg(const ViewScene& scene, int every) {
  if (every < 1) throw ConfigError("filmstrip: expected a frame step >= 1, found " + std::to_string(every));
  std::vector<const ViewTrack*> tracks;
  for (const ViewTrack& t : scene.tracks)
    if (t.episode == 0 && !t.frames.empty()) tracks.push_back(&t);
  if (tracks.empty()) throw ConfigError("filmstrip: expected a track of episode 0, found none");
  std::size_t frames = 0;
  for (const ViewTrack* t : tracks) frames = std::max(frames, t->frames.size());
  std::vector<std::size_t> sampled;
  for (std::size_t k = 0; k < frames; k += static_cast<std::size_t>(every)) sampled.push_back(k);
  if (sampled.back() != frames - 1) sampled.push_back(frames - 1);
  // Every panel's outlines, relative to the first track's torso x at that frame.
  std::vector<std::vector<Drawn>> panels;
  std::vector<double> panel_x;
  double half_w = 0.3, top = 0.5, bottom = 0.0;
  for (std::size_t k : sampled) {
    const ViewTrack& lead = *tracks.front();
    const double cx = lead.torso[std::min(k, lead.torso.size() - 1)][0];
    panel_x.push_back(cx);
    std::vector<Drawn> d;
    for (const ViewTrack* t : tracks) {
      const auto& f = t->frames[std::min(k, t->frames.size() - 1)];
      for (std::size_t l = 0; l < f.size() && l < scene.shapes.size(); ++l)
        for (const LinkShape& s : scene.shapes[l]) {
          double depth = 0.0;
          std::vector<Point> poly = outline(s, iso(f[l]), depth);
          Drawn x{std::move(poly), depth, t->imagined};
          for (Point& p : x.poly) {
            p.x() -= cx;
            half_w = std::max(half_w, std::abs(p.x()));
            top = std::max(top, p.y());
            bottom = std::min(bottom, p.y());
          }
          d.push_back(std::move(x));
        }
    }
    std::stable_sort(d.begin(), d.end(), [](const Drawn& a, const Drawn& b) { return a.depth > b.depth; });
    panels.push_back(std::move(d));
  }
  const double margin = 0.1, scale = 200.0 / (top - bottom + 2 * margin);  // px per m
  const double pw = (2 * half_w + 2 * margin) * scale, ph = (top - bottom + 2 * margin) * scale;
  const double head = 40, foot = 34;
  std::ostringstream o;
  o.precision(5);
  const bool any_imagined = std::any_of(tracks.begin(), tracks.end(), [](const ViewTrack* t) { return t->imagined; });
  const std::string title = scene.title + ": side view every " + std::to_string(every) + " steps" +
                            (any_imagined ? " (solid: real, dashed blue: imagined)" : "");
  const double width = std::max(pw * static_cast<double>(panels.size()), 16 + svg_text_width(title, 14)),
               height = head + ph + foot;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n<text x=\"8\" y=\"18\" font-size=\"14\">"
    << xml_escape(title)
    << "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double x0 = pw * static_cast<double>(i);
    auto X = [&](double x) { return x0 + (x + half_w + margin) * scale; };
    auto Y = [&](double z) { return head + (top + margin - z) * scale; };
    o << "<line x1=\"" << x0 << "\" y1=\"" << Y(0) << "\" x2=\"" << x0 + pw << "\" y2=\"" << Y(0)
      << "\" stroke=\"#888\"/>\n";
    if (i > 0) o << "<line x1=\"" << x0 << "\" y1=\"" << head << "\" x2=\"" << x0 << "\" y2=\"" << head + ph << "\" stroke=\"#ddd\"/>\n";
    for (const Drawn& d : panels[i]) {
      o << "<polygon points=\"";
      for (const Point& p : d.poly) o << X(p.x()) << ',' << Y(p.y()) << ' ';
      o << (d.imagined ? "\" fill=\"#40b8e8\" fill-opacity=\"0.3\" stroke=\"#1f77b4\" stroke-dasharray=\"3,2\"/>\n"
                       : "\" fill=\"#e07020\" fill-opacity=\"0.85\" stroke=\"#5a2a08\" stroke-width=\"0.8\"/>\n");
    }
    o << "<text x=\"" << x0 + pw / 2 << "\" y=\"" << head + ph + 14 << "\" text-anchor=\"middle\">step " << sampled[i]
      << "</text>\n<text x=\"" << x0 + pw / 2 << "\" y=\"" << head + ph + 28 << "\" text-anchor=\"middle\" fill=\"#555\">x = "
      << std::round(panel_x[i] * 100) / 100 << " m</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_filmstrip_svg(const std::filesystem::path& path, const ViewScene& scene, int every) {
  write_atomic(path, filmstrip_svg(scene, every));
}

}  // namespace selfmodel
