// Structural pre-parse checks (src/core/input_limits.cpp) and their use before urdfdom and
// yaml-cpp: hostile nesting gives a clear error instead of a stack overflow in the parser.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "selfmodel/core/config.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/input_limits.hpp"
#include "selfmodel/sim/robot_model.hpp"
#include "support/app_runner.hpp"

using namespace selfmodel;
namespace fs = std::filesystem;

namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// `depth` nested <x> elements inside the given robot's link (a well-formed XML file).
std::string deep_urdf(int depth) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"deep\">\n <link name=\"body\">\n" + repeat("<x>", depth) +
         repeat("</x>", depth) + "\n </link>\n</robot>\n";
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(XmlStructure, AcceptsShippedRobotsAndCountsOnlyElements) {
  for (const char* name : {"hopper", "ant", "humanoid", "quadruped12"}) {
    const fs::path urdf = fs::path(SELFMODEL_SOURCE_DIR) / "robots" / (std::string(name) + ".urdf");
    std::ifstream in(urdf, std::ios::binary);
    ASSERT_TRUE(in) << urdf;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(check_xml_structure(text), "") << urdf;
    EXPECT_EQ(check_utf8_text(text), "") << urdf;
    EXPECT_EQ(check_urdf_link_cycles(text), "") << urdf;
  }
  // Comments, CDATA, PIs, DOCTYPE and '>' inside attribute values do not open elements.
  const std::string tricky = "<?xml version=\"1.0\"?><!DOCTYPE r [<!ENTITY e \"<a>\">]><r a=\"<b>\" c='>'>" +
                             repeat("<!-- <x> -->", 100) + "<![CDATA[<y><y><y>]]><z/><z/></r>";
  EXPECT_EQ(check_xml_structure(tricky, 2, 10), "");
}

TEST(XmlStructure, RejectsDepthAndCountAboveTheLimitsWithThePosition) {
  EXPECT_EQ(check_xml_structure(repeat("<a>", 64) + repeat("</a>", 64)), "");
  const std::string deep = check_xml_structure("<r>\n" + repeat("<a>", 64));
  EXPECT_NE(deep.find("line 2, column 190"), std::string::npos) << deep;
  EXPECT_NE(deep.find("deeper than 64"), std::string::npos) << deep;
  // Siblings do not nest; end tags close.
  EXPECT_EQ(check_xml_structure(repeat("<a></a>", 1000) + repeat("<b/>", 1000), 2, 2000), "");
  const std::string many = check_xml_structure("<r>" + repeat("<b/>", 10), 64, 10);
  EXPECT_NE(many.find("more than 10 XML elements"), std::string::npos) << many;
}

TEST(XmlStructure, AHugeDeepUrdfIsRefusedFastInsteadOfCrashingTheParser) {
  // ~700 kB, 116k levels: urdfdom's parser overflowed the stack on this (issue 15).
  const fs::path file = test_support::scratch_dir("deep_urdf") / "deep.urdf";
  std::ofstream(file) << deep_urdf(116000);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = error_of([&] { load_robot(file.string()); });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(msg.find("deeper than 64"), std::string::npos) << msg;
  EXPECT_NE(msg.find("deep.urdf"), std::string::npos) << msg;
  EXPECT_LT(s, 2.0) << "the check must be linear";
  // Many flat elements (above the count limit) are refused too.
  std::ofstream(file) << "<robot name=\"flat\"><link name=\"b\">" + repeat("<x/>", 200001) + "</link></robot>";
  EXPECT_NE(error_of([&] { load_robot(file.string()); }).find("more than 200000 XML elements"), std::string::npos);
}

TEST(UrdfCycles, ACycleAmongJointLinksIsFoundBeforeUrdfdom) {
  auto joint = [](const char* p, const char* c) {
    return std::string("<joint name=\"j\" type=\"fixed\"><parent link=\"") + p + "\"/><child  link = '" + c + "'/></joint>";
  };
  EXPECT_EQ(check_urdf_link_cycles(joint("a", "b") + joint("b", "c") + joint("a", "d")), "");
  const std::string m = check_urdf_link_cycles(joint("a", "b") + joint("b", "c") + joint("c", "a"));
  EXPECT_NE(m.find("form a cycle through link"), std::string::npos) << m;
  EXPECT_NE(check_urdf_link_cycles(joint("x", "x")), "");
  // <parent_frame> is not <parent>; an unterminated joint is left to the parser.
  EXPECT_EQ(check_urdf_link_cycles("<joint><parent_frame link=\"b\"/><parent link=\"a\"/><child link=\"b\"/></joint><joint"), "");
}

TEST(YamlNesting, CountsFlowAndBlockLevels) {
  EXPECT_EQ(check_yaml_nesting("a:\n  b:\n    c: [1, {d: [2]}]\n"), "");
  // The line's own block level counts too (the scan may over-count by one, never under-count).
  EXPECT_EQ(check_yaml_nesting(repeat("[", 63) + repeat("]", 63)), "");
  EXPECT_NE(check_yaml_nesting(repeat("[", 64) + repeat("]", 64)).find("deeper than 64"), std::string::npos);
  EXPECT_NE(check_yaml_nesting("x: " + repeat("{a: ", 70)).find("line 1"), std::string::npos);
  // Block nesting by indentation and by "- - - x" on one line.
  std::string block;
  for (int i = 0; i < 70; ++i) block += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  EXPECT_NE(check_yaml_nesting(block).find("line 65"), std::string::npos) << check_yaml_nesting(block);
  EXPECT_NE(check_yaml_nesting(repeat("- ", 70) + "x\n"), "");
  EXPECT_EQ(check_yaml_nesting(repeat("- ", 30) + "x\n"), "");
  // Brackets in comments, quoted scalars and mid-token plain scalars do not count.
  EXPECT_EQ(check_yaml_nesting("a: '" + repeat("[", 100) + "'\nb: \"" + repeat("{", 100) + "\"\n# " +
                               repeat("[", 100) + "\nc: x" + repeat("[", 100) + "\n"),
            "");
}

TEST(YamlNesting, ConfigFilesAndSetValuesAreCheckedBeforeYamlCpp) {
  const std::string deep = "a: " + repeat("[", 100000) + repeat("]", 100000) + "\n";
  const std::string m1 = error_of([&] { Config::from_string(deep, "deep.yaml"); });
  EXPECT_NE(m1.find("deep.yaml"), std::string::npos) << m1;
  EXPECT_NE(m1.find("deeper than 64"), std::string::npos) << m1;
  Config c;
  const std::string m2 = error_of([&] { c.set("a.b=" + repeat("[", 100000)); });
  EXPECT_NE(m2.find("--set 'a.b=...'"), std::string::npos) << m2;
  EXPECT_NE(m2.find("deeper than 64"), std::string::npos) << m2;
  EXPECT_NO_THROW(c.set("a.b=[[1, 2], [3]]"));
}

TEST(Utf8, ValidTextPassesAndEachKindOfBadByteIsNamed) {
  EXPECT_EQ(check_utf8_text("plain ascii\ttab\r\n"), "");
  EXPECT_EQ(check_utf8_text("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96"), "");  // é € 🤖
  EXPECT_NE(check_utf8_text("ab\xff").find("invalid UTF-8 byte 0xff at line 1, column 3"), std::string::npos);
  EXPECT_NE(check_utf8_text("x\n\xff").find("line 2, column 1"), std::string::npos);
  EXPECT_NE(check_utf8_text("x\n\xe9tt").find("continuation byte 0x74 at line 2, column 2"), std::string::npos);
  EXPECT_NE(check_utf8_text("\xc0\xaf").find("invalid UTF-8 byte 0xc0"), std::string::npos);      // overlong '/'
  EXPECT_NE(check_utf8_text("\xe0\x80\xaf").find("overlong"), std::string::npos);
  EXPECT_NE(check_utf8_text("\xed\xa0\x80").find("surrogate"), std::string::npos);               // U+D800
  EXPECT_NE(check_utf8_text("\xf4\x90\x80\x80").find("above U+10FFFF"), std::string::npos);
  EXPECT_NE(check_utf8_text("\xe2\x82").find("truncated"), std::string::npos);
  EXPECT_NE(check_utf8_text("\xe2(\xa1").find("continuation"), std::string::npos);
  EXPECT_NE(check_utf8_text(std::string("a\0b", 3)).find("control byte 0x00"), std::string::npos);
  EXPECT_NE(check_utf8_text("a\x1b[0m").find("control byte 0x1b"), std::string::npos);
}
