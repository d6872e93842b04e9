#pragma once
/// @file
/// The viewer's outputs (docs/viewer.md): one self-contained HTML page (three.js from Debian's
/// libjs-three inlined, no network, opens from file://) replaying a ViewScene in 3D, and a
/// filmstrip SVG (side view of the robot every k steps) for documents without a browser.
#include <filesystem>
#include <string>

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

/// The filmstrip as an SVG document (see write_filmstrip_svg).
std::string filmstrip_svg(const ViewScene& scene, int every);

/// A side view (world x to the right, z up) of the robot every `every` frames of the tracks of
/// episode 0, one panel per sampled frame in a row, real tracks solid, imagined ones dashed and
/// translucent; each link's shapes are drawn as their projected outlines. Writes `path`
/// atomically. Throws ConfigError if every < 1 or the scene has no track, IoError.
void write_filmstrip_svg(const std::filesystem::path& path, const ViewScene& scene, int every);

}  // namespace selfmodel
