#include "harness/eval/junit.h"

#include <cmath>
#include <cstdio>

namespace hallway::harness {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') ? '?' : c;
    }
  }
  return out;
}

// A time attribute as the Jenkins xunit schema takes it: seconds with at most 3 decimals (%.6g
// wrote 1.23457e+06 or 12.3457, which it rejects).
std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::isfinite(s) && s > 0.0 ? s : 0.0);
  return buf;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string test_case(const std::string& suite, const Check& c) {
  std::string out = "    <testcase classname=\"" + escaped(suite) + "\" name=\"" + escaped(check_name(c)) + "\">";
  const std::string measured = c.measured ? "measured " + number(c.value) + ", limit " + number(c.bound)
                                          : "not measured (no sample), limit " + number(c.bound);
  if (!c.ran)
    out += "<skipped message=\"the variant did not run\"/>";
  else if (!c.passed)
    out += "<failure type=\"bound\" message=\"" + escaped(measured) + "\">" +
           escaped(check_name(c) + " failed: " + measured) + "</failure>";
  else
    out += "<system-out>" + escaped(measured) + "</system-out>";
  return out + "</testcase>\n";
}

}  // namespace

std::string junit_xml(const std::vector<JunitSuite>& suites) {
  std::size_t tests = 0, failures = 0;
  std::string body;
  for (const JunitSuite& s : suites) {
    std::size_t t = 0, f = 0, skipped = 0;
    std::string cases;
    for (const Check& c : s.checks) {
      ++t;
      f += c.ran && !c.passed;
      skipped += !c.ran;
      cases += test_case(s.name, c);
    }
    for (const auto& [variant, why] : s.external_failures) {
      ++t, ++f;
      cases += "    <testcase classname=\"" + escaped(s.name) + "\" name=\"" + escaped(variant) +
               " external localizer ran\"><failure type=\"external\" message=\"" + escaped(why) + "\">" + escaped(why) +
               "</failure></testcase>\n";
    }
    body += "  <testsuite name=\"" + escaped(s.name) + "\" tests=\"" + std::to_string(t) + "\" failures=\"" +
            std::to_string(f) + "\" errors=\"0\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
            seconds(s.time_s) + "\">\n" + cases + "  </testsuite>\n";
    tests += t;
    failures += f;
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"hallway\" tests=\"" + std::to_string(tests) +
         "\" failures=\"" + std::to_string(failures) + "\" errors=\"0\">\n" + body + "</testsuites>\n";
}

}  // namespace hallway::harness
