#pragma once
/// @file
/// Structural checks run on untrusted text before a recursive third-party parser sees it
/// (urdfdom's XML parser, yaml-cpp), so that a hostile or broken file gives an error instead of
/// a stack overflow; and UTF-8 validation of names that end up in output files. Each check
/// returns "" when the text is acceptable, else a one-line description of the first problem
/// with its line and column, for the caller to wrap in its own error type.
#include <cstdint>
#include <string>
#include <string_view>

namespace selfmodel {

/// Deepest element nesting accepted in an XML file (a URDF nests at most 5-6 deep).
constexpr int kMaxXmlDepth = 64;
/// Most elements accepted in an XML file (1024 links with visuals, collisions and joints need
/// about 25 000).
constexpr std::int64_t kMaxXmlElements = 200000;
/// Deepest block or flow nesting accepted in a YAML file (configs nest at most 4-5 deep).
constexpr int kMaxYamlDepth = 64;

/// "" if every element of `xml` nests at most `max_depth` deep and there are at most
/// `max_elements` elements; else e.g. "line 3, column 7: elements nest deeper than 64". Comments,
/// CDATA, processing instructions, DOCTYPE and quoted attribute values are skipped; the scan is
/// linear in the text and never recurses. It does not check well-formedness (the parser does).
std::string check_xml_structure(std::string_view xml, int max_depth = kMaxXmlDepth,
                                std::int64_t max_elements = kMaxXmlElements);

/// "" if `yaml` nests at most `max_depth` deep (flow `[`/`{` levels plus block levels from
/// indentation and `- ` entries); else the line and column where the limit is passed. A
/// conservative linear scan (it may over-count, never under-count, nesting levels).
std::string check_yaml_nesting(std::string_view yaml, int max_depth = kMaxYamlDepth);

/// "" unless the `<joint>` elements of URDF text `xml` link their `<parent link=...>` and
/// `<child link=...>` into a cycle; else e.g. "the joints' parent and child links form a cycle
/// through link 'a'". urdfdom leaks the links of a cyclic tree (shared_ptr cycles, found by
/// fuzzing), so load_robot rejects a cycle before urdfdom parses the file. A linear text scan
/// (comments are not skipped: a commented-out joint can only cause a false cycle report, never
/// hide one that urdfdom sees).
std::string check_urdf_link_cycles(std::string_view xml);

/// "" if `text` is valid UTF-8 (no overlong forms, surrogates or code points above U+10FFFF)
/// with no NUL or other C0 control byte except tab, line feed and carriage return; else e.g.
/// "invalid UTF-8 byte 0xff at line 2, column 14".
std::string check_utf8_text(std::string_view text);

}  // namespace selfmodel
