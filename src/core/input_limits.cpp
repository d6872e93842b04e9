#include "selfmodel/core/input_limits.hpp"

#include <cstdio>
#include <map>
#include <set>
#include <vector>

namespace selfmodel {
namespace {

// Line and column (1-based) of byte offset `pos`, for messages.
std::string where(std::string_view text, std::size_t pos) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// Offset just past the first `end` at or after `from`, or npos.
std::size_t skip_past(std::string_view text, std::size_t from, std::string_view end) {
  const std::size_t p = text.find(end, from);
  return p == std::string_view::npos ? p : p + end.size();
}

}  // namespace

std::string check_xml_structure(std::string_view xml, int max_depth, std::int64_t max_elements) {
  int depth = 0;
  std::int64_t elements = 0;
  std::size_t i = 0;
  const std::size_t n = xml.size();
  while (i < n) {
    const std::size_t lt = xml.find('<', i);
    if (lt == std::string_view::npos) break;
    const std::string_view rest = xml.substr(lt);
    std::size_t next = std::string_view::npos;
    if (rest.substr(0, 4) == "<!--") {
      next = skip_past(xml, lt + 4, "-->");
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      next = skip_past(xml, lt + 9, "]]>");
    } else if (rest.substr(0, 2) == "<?") {
      next = skip_past(xml, lt + 2, "?>");
    } else if (rest.substr(0, 2) == "<!") {
      // DOCTYPE and friends; an internal subset [...] may hold '>' characters.
      int brackets = 0;
      for (std::size_t k = lt + 2; k < n; ++k) {
        if (xml[k] == '[') ++brackets;
        if (xml[k] == ']') --brackets;
        if (xml[k] == '>' && brackets <= 0) {
          next = k + 1;
          break;
        }
      }
    } else {
      // A start, end or empty-element tag: find its '>' outside quoted attribute values.
      const bool end_tag = rest.size() > 1 && rest[1] == '/';
      char quote = 0;
      std::size_t k = lt + 1;
      for (; k < n; ++k) {
        const char c = xml[k];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (k >= n) return "";  // unterminated tag: the parser reports it (no recursion past here)
      const bool empty_element = !end_tag && k > lt + 1 && xml[k - 1] == '/';
      if (end_tag) {
        if (depth > 0) --depth;
      } else {
        if (++elements > max_elements)
          return where(xml, lt) + ": more than " + std::to_string(max_elements) + " XML elements (the limit)";
        if (!empty_element && ++depth > max_depth)
          return where(xml, lt) + ": XML elements nest deeper than " + std::to_string(max_depth) + " levels (the limit)";
      }
      next = k + 1;
    }
    if (next == std::string_view::npos) return "";  // unterminated comment etc.: the parser reports it
    i = next;
  }
  return "";
}

std::string check_yaml_nesting(std::string_view yaml, int max_depth) {
  // Block levels: a stack of the indentation columns of open block nodes; flow levels: the
  // number of open '[' / '{' (they may span lines). Quoted scalars and comments are skipped.
  std::vector<std::size_t> indents;
  int flow = 0;
  std::size_t i = 0;
  const std::size_t n = yaml.size();
  auto too_deep = [&](std::size_t pos) {
    return where(yaml, pos) + ": YAML nests deeper than " + std::to_string(max_depth) + " levels (the limit)";
  };
  while (i < n) {
    const std::size_t eol = std::min(n, yaml.find('\n', i));
    std::size_t k = i;
    while (k < eol && (yaml[k] == ' ' || yaml[k] == '\t')) ++k;
    const bool blank = k >= eol || yaml[k] == '#' || yaml[k] == '\r';
    // Indentation is tracked inside flow collections too (it over-counts there, never under).
    if (!blank) {
      // Each "- " or "? " or ": " block indicator at the start opens one more level.
      std::size_t col = k - i;
      while (indents.size() && indents.back() >= col) indents.pop_back();
      indents.push_back(col);
      while (k + 1 < eol && (yaml[k] == '-' || yaml[k] == '?' || yaml[k] == ':') && (yaml[k + 1] == ' ' || yaml[k + 1] == '\t')) {
        k += 2;
        while (k < eol && (yaml[k] == ' ' || yaml[k] == '\t')) ++k;
        indents.push_back(k - i);
      }
      if (static_cast<int>(indents.size()) > max_depth) return too_deep(k);
    }
    // The rest of the line: flow brackets outside quotes and comments.
    char quote = 0;
    for (std::size_t p = k; p < eol; ++p) {
      const char c = yaml[p];
      if (quote) {
        if (c == quote) quote = 0;
        if (quote == '"' && c == '\\') ++p;
        continue;
      }
      if (c == '"' || c == '\'') {
        // A quote starts a quoted scalar only at the start of a token.
        if (p == k || yaml[p - 1] == ' ' || yaml[p - 1] == '[' || yaml[p - 1] == '{' || yaml[p - 1] == ',' ||
            yaml[p - 1] == ':')
          quote = c;
      } else if (c == '#' && (p == k || yaml[p - 1] == ' ' || yaml[p - 1] == '\t')) {
        break;
      } else if ((c == '[' || c == '{') && (flow > 0 || p == k || yaml[p - 1] == ' ' || yaml[p - 1] == '\t' ||
                                            yaml[p - 1] == ',' || yaml[p - 1] == ':')) {
        // In block context only at the start of a token ("x[1" is a plain scalar there).
        if (++flow + static_cast<int>(indents.size()) > max_depth) return too_deep(p);
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    i = eol + 1;
  }
  return "";
}

namespace {
// The value of attribute `attr` of the first `<tag` element in `s` ("" if none).
std::string attribute_of(std::string_view s, std::string_view tag, std::string_view attr) {
  for (std::size_t p = s.find(tag); p != std::string_view::npos; p = s.find(tag, p + 1)) {
    const std::size_t after = p + tag.size();
    if (after < s.size() && s[after] != ' ' && s[after] != '\t' && s[after] != '\n' && s[after] != '\r' &&
        s[after] != '/' && s[after] != '>')
      continue;  // e.g. <parent_x
    const std::size_t end = s.find('>', p);
    const std::string_view el = s.substr(p, end == std::string_view::npos ? std::string_view::npos : end - p);
    for (std::size_t a = el.find(attr); a != std::string_view::npos; a = el.find(attr, a + 1)) {
      std::size_t k = a + attr.size();
      while (k < el.size() && (el[k] == ' ' || el[k] == '\t')) ++k;
      if (k >= el.size() || el[k] != '=') continue;
      ++k;
      while (k < el.size() && (el[k] == ' ' || el[k] == '\t')) ++k;
      if (k >= el.size() || (el[k] != '"' && el[k] != '\'')) continue;
      const std::size_t close = el.find(el[k], k + 1);
      if (close == std::string_view::npos) return "";
      return std::string(el.substr(k + 1, close - k - 1));
    }
    return "";
  }
  return "";
}
}  // namespace

std::string check_urdf_link_cycles(std::string_view xml) {
  std::multimap<std::string, std::string> parents;  // child link -> parent link
  for (std::size_t p = xml.find("<joint"); p != std::string_view::npos; p = xml.find("<joint", p + 1)) {
    const std::size_t end = xml.find("</joint>", p);
    const std::string_view body = xml.substr(p, end == std::string_view::npos ? std::string_view::npos : end - p);
    const std::string parent = attribute_of(body, "<parent", "link"), child = attribute_of(body, "<child", "link");
    if (!parent.empty() && !child.empty()) parents.emplace(child, parent);
    if (end == std::string_view::npos) break;
  }
  // Depth-first search for a cycle over child -> parent edges (iterative: no recursion).
  std::map<std::string, int> state;  // 1 = on the current path, 2 = done
  for (const auto& start : parents) {
    if (state[start.first]) continue;
    std::vector<std::pair<std::string, std::multimap<std::string, std::string>::const_iterator>> stack;
    stack.emplace_back(start.first, parents.lower_bound(start.first));
    state[start.first] = 1;
    while (!stack.empty()) {
      auto& [link, it] = stack.back();
      if (it == parents.end() || it->first != link) {
        state[link] = 2;
        stack.pop_back();
        continue;
      }
      const std::string next = (it++)->second;
      const int st = state[next];
      if (st == 1) return "the joints' parent and child links form a cycle through link '" + next + "'";
      if (st == 0) {
        state[next] = 1;
        stack.emplace_back(next, parents.lower_bound(next));
      }
    }
  }
  return "";
}

std::string check_utf8_text(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  auto bad = [&](std::size_t pos, const char* what) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", s[pos]);
    return std::string(what) + " " + hex + " at " + where(text, pos);
  };
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return bad(i, "control byte");
      if (c == 0x7f) return bad(i, "control byte");
      ++i;
      continue;
    }
    int len = 0;
    std::uint32_t cp = 0, min = 0;
    if (c >= 0xc2 && c <= 0xdf) len = 2, cp = c & 0x1f, min = 0x80;
    else if (c >= 0xe0 && c <= 0xef) len = 3, cp = c & 0x0f, min = 0x800;
    else if (c >= 0xf0 && c <= 0xf4) len = 4, cp = c & 0x07, min = 0x10000;
    else return bad(i, "invalid UTF-8 byte");
    if (i + static_cast<std::size_t>(len) > n) return bad(i, "truncated UTF-8 sequence starting with byte");
    for (int k = 1; k < len; ++k) {
      if ((s[i + k] & 0xc0) != 0x80) return bad(i + k, "invalid UTF-8 continuation byte");
      cp = (cp << 6) | (s[i + k] & 0x3f);
    }
    if (cp < min) return bad(i, "overlong UTF-8 sequence starting with byte");
    if (cp >= 0xd800 && cp <= 0xdfff) return bad(i, "UTF-8-encoded surrogate starting with byte");
    if (cp > 0x10ffff) return bad(i, "UTF-8 code point above U+10FFFF starting with byte");
    i += static_cast<std::size_t>(len);
  }
  return "";
}

}  // namespace selfmodel
