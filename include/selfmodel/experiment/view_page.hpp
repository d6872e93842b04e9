#pragma once
/// @file
/// The viewer's outputs (docs/viewer.md): one self-contained HTML page (three.js from Debian's
/// libjs-three inlined, no network, opens from file://) replaying a ViewScene in 3D, and a
/// filmstrip SVG (side view of the robot every k steps) for documents without a browser.
#include <filesystem>
#include <string>

#include "selfmodel/core/config.hpp"
#include "selfmodel/experiment/view_record.hpp"

namespace selfmodel {

/// Where the three.js files are read from: $SELFMODEL_THREE_JS_DIR if set, else Debian's
/// /usr/share/javascript/three (package libjs-three: three.min.js and
/// examples/js/controls/OrbitControls.js).
std::filesystem::path three_js_directory();

/// The page's scene data as JSON text: title, dt, link and foot names, shapes, and per track
/// its label, group, episode, imagined flag, poses (7 numbers x, y, z, qx, qy, qz, qw per link
/// and frame, 5 decimals), torso centre of mass (x, y, z per frame), returns, contacts and error
/// (null where undefined).
std::string view_scene_json(const ViewScene& scene);

/// The whole page for `scene` with three.js read from three_js_directory(). The page draws the
/// robot's links from their collision shapes, a ground grid with 1 m marks, orbit controls, a
/// camera following the base, play/pause, speed, a timeline (the URL fragment `#t=STEP&e=EPISODE
/// &follow=0|1&view=side|orbit&size=WxH` sets the start; size fixes the 3D view's pixels, for
/// reproducible screenshots), the step, return so far and contacts of every
/// track, imagined tracks as translucent ghosts with their error curve under the timeline. It
/// reports its state (frame, links drawn, projected base positions, script errors) as JSON in
/// the element #state for tests
/// (base_screen: the torso centre of mass of each shown track in page pixels). Throws IoError naming the missing three.js file.
std::string view_html(const ViewScene& scene);

/// Writes view_html(scene) to `path` atomically. Throws IoError.
void write_view_html(const std::filesystem::path& path, const ViewScene& scene);

/// How write_filmstrip_svg draws the strip.
struct FilmstripOptions {
  int every = 10;    ///< frames between panels (>= 1); the last frame is always drawn
  int episode = 0;   ///< which episode of every lane is drawn (>= 0)
  int decimals = 1;  ///< decimals of the SVG's pixel coordinates (0 to 3): file size against precision
  /// Throws ConfigError naming the bad field (prefix `filmstrip.`).
  void validate() const;
  /// Config reflection: visits every field with its YAML key, help text and range (core/config.hpp).
  template <class V>
  void visit(V& v) {
    v("every", every, "frames between panels", Range::at_least(1));
    v("episode", episode, "episode of every lane to draw", Range::at_least(0));
    v("decimals", decimals, "decimals of pixel coordinates", Range::closed(0, 3));
  }
};

/// The filmstrip as an SVG document (see write_filmstrip_svg).
std::string filmstrip_svg(const ViewScene& scene, const FilmstripOptions& options = {});

/// A side view (world x to the right, z up) of the robot every `options.every` frames of
/// episode `options.episode`: one row per track of that episode in scene order (each lane's real
/// track, then its imagined twin), headed by the track's label, its torso's x displacement and z range,
/// one panel per sampled frame; each panel is centred on that track's own torso x (printed under
/// it), all rows share one scale (px per m). Real tracks are solid, imagined ones dashed and
/// translucent; each link's shapes are drawn as their projected outlines, far ones first. Writes
/// `path` atomically. Throws ConfigError for bad options or if no track has that episode
/// (naming the episodes there are), IoError.
void write_filmstrip_svg(const std::filesystem::path& path, const ViewScene& scene,
                         const FilmstripOptions& options = {});

}  // namespace selfmodel
