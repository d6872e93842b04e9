#pragma once
// Private: the viewer page's template (view_page_template.cpp), filled by view_page.cpp.
namespace selfmodel::view_detail {

/// The HTML page with slots @TITLE@ (HTML-escaped title, twice), @THREE@ and @ORBIT@ (the
/// three.js scripts) and @DATA@ (view_scene_json).
extern const char* const kPageTemplate;

}  // namespace selfmodel::view_detail
