// The viewer's page (scene JSON + three.js + the template) and the filmstrip SVG.
#include "selfmodel/experiment/view_page.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "experiment/view_internal.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/svg_plot.hpp"

namespace selfmodel {

namespace {

// A number with at most `decimals` decimals, trailing zeros dropped; null if not finite.
void put(std::string& o, double x, int decimals = 5) {
  if (!std::isfinite(x)) {
    o += "null";
    return;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  o += s;
}

template <class Range>
void put_list(std::string& o, const Range& xs, int decimals = 5) {
  o += '[';
  bool first = true;
  for (double x : xs) {
    if (!first) o += ',';
    first = false;
    put(o, x, decimals);
  }
  o += ']';
}

void put_string(std::string& o, const std::string& s) { o += nlohmann::json(s).dump(); }

void put_shape(std::string& o, const LinkShape& s) {
  static const char* kinds[] = {"box", "sphere", "cylinder", "capsule", "mesh"};
  o += "{\"k\":\"";
  o += kinds[static_cast<int>(s.kind)];
  o += "\",\"p\":";
  put_list(o, s.origin.position, 6);
  o += ",\"q\":";
  put_list(o, s.origin.orientation, 6);
  o += ",\"r\":";
  put(o, s.radius, 6);
  o += ",\"l\":";
  put(o, s.length, 6);
  o += ",\"h\":";
  put_list(o, s.half_extents, 6);
  if (s.kind == LinkShape::Kind::kMesh) {
    o += ",\"v\":[";
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
      if (i) o += ',';
      for (int k = 0; k < 3; ++k) {
        if (k) o += ',';
        put(o, s.vertices[i][static_cast<std::size_t>(k)], 5);
      }
    }
    o += "],\"f\":[";
    for (std::size_t i = 0; i < s.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        if (i || k) o += ',';
        o += std::to_string(s.triangles[i][static_cast<std::size_t>(k)]);
      }
    o += ']';
  }
  o += '}';
}

void put_track(std::string& o, const ViewTrack& t) {
  o += "{\"label\":";
  put_string(o, t.label);
  o += ",\"group\":" + std::to_string(t.group) + ",\"episode\":" + std::to_string(t.episode) +
       ",\"imagined\":" + (t.imagined ? "true" : "false") + ",\"poses\":[";
  for (std::size_t f = 0; f < t.frames.size(); ++f) {
    if (f) o += ',';
    o += '[';
    for (std::size_t l = 0; l < t.frames[f].size(); ++l) {
      if (l) o += ',';
      const Pose& p = t.frames[f][l];
      for (int k = 0; k < 3; ++k) put(o, p.position[static_cast<std::size_t>(k)]), o += ',';
      for (int k = 0; k < 4; ++k) {
        if (k) o += ',';
        put(o, p.orientation[static_cast<std::size_t>(k)]);
      }
    }
    o += ']';
  }
  o += "],\"torso\":[";
  for (std::size_t f = 0; f < t.torso.size(); ++f) {
    if (f) o += ',';
    put_list(o, std::array<double, 3>{t.torso[f][0], t.torso[f][1], t.torso[f][2]}, 4);
  }
  o += "],\"returns\":";
  put_list(o, t.returns, 4);
  o += ",\"contacts\":[";
  for (Eigen::Index r = 0; r < t.contacts.rows(); ++r) {
    if (r) o += ',';
    put_list(o, t.contacts.row(r), 0);
  }
  o += ']';
  if (!t.error.empty()) {
    o += ",\"error\":";
    put_list(o, t.error, 4);
  }
  o += '}';
}

std::string read_three(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw IoError("view page: expected three.js at " + file.string() +
                  ", found no such file (install Debian's libjs-three, see scripts/install-deps.sh, "
                  "or set SELFMODEL_THREE_JS_DIR)");
  std::string js = read_file(file);
  // Inline scripts end at the first "</script"; the text must not contain one.
  for (std::size_t i = js.find("</script"); i != std::string::npos; i = js.find("</script", i)) js.replace(i, 2, "<\\/");
  return js;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t i = s.find(from); i != std::string::npos; i = s.find(from, i + to.size())) s.replace(i, from.size(), to);
}

}  // namespace

std::filesystem::path three_js_directory() {
  const char* env = std::getenv("SELFMODEL_THREE_JS_DIR");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path("/usr/share/javascript/three");
}

std::string view_scene_json(const ViewScene& scene) {
  std::string o = "{\"title\":";
  put_string(o, scene.title);
  o += ",\"robot\":";
  put_string(o, scene.robot);
  o += ",\"dt\":";
  put(o, scene.dt, 9);
  o += ",\"links\":[";
  for (std::size_t i = 0; i < scene.link_names.size(); ++i) o += (i ? "," : ""), put_string(o, scene.link_names[i]);
  o += "],\"feet\":[";
  for (std::size_t i = 0; i < scene.foot_names.size(); ++i) o += (i ? "," : ""), put_string(o, scene.foot_names[i]);
  o += "],\"shapes\":[";
  for (std::size_t l = 0; l < scene.shapes.size(); ++l) {
    o += l ? ",[" : "[";
    for (std::size_t k = 0; k < scene.shapes[l].size(); ++k) o += k ? "," : "", put_shape(o, scene.shapes[l][k]);
    o += ']';
  }
  o += "],\"torso_link\":" + std::to_string(scene.torso_link) + ",\"tracks\":[";
  for (std::size_t t = 0; t < scene.tracks.size(); ++t) o += t ? "," : "", put_track(o, scene.tracks[t]);
  o += "]}";
  replace_all(o, "</", "<\\/");  // JSON allows \/; the script element must not end early
  return o;
}

std::string view_html(const ViewScene& scene) {
  const std::filesystem::path dir = three_js_directory();
  const std::string three = read_three(dir / "three.min.js");
  const std::string orbit = read_three(dir / "examples" / "js" / "controls" / "OrbitControls.js");
  std::string page = view_detail::kPageTemplate;
  replace_all(page, "@TITLE@", xml_escape(scene.title));
  // The data last: the other slots' text must not be searched for slot names.
  const std::size_t t = page.find("@THREE@");
  page.replace(t, 7, three);
  const std::size_t b = page.find("@ORBIT@", t + three.size());
  page.replace(b, 7, orbit);
  const std::size_t d = page.find("@DATA@", b + orbit.size());
  page.replace(d, 6, view_scene_json(scene));
  return page;
}

void write_view_html(const std::filesystem::path& path, const ViewScene& scene) {
  write_atomic(path, view_html(scene));
}

}  // namespace selfmodel
