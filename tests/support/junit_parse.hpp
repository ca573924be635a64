#pragma once
// A JUnit XML file as a CI's reader sees it, parsed by Python's XML parser (not by the code
// that wrote it): the root's "tests failures skipped", then one line per testcase,
// "classname|name|failure message|skipped". A file that does not parse gives Python's error.
#include <cstdio>
#include <filesystem>
#include <string>

#include "run_gyrorig.hpp"

namespace gyrorig::testing {

inline std::string junit_summary(const std::filesystem::path& xml) {
  TempDir dir("junit_parse");
  const auto script = dir.path() / "p.py";
  write_text(script,
             "import sys, xml.etree.ElementTree as E\n"
             "r = E.parse(sys.argv[1]).getroot()\n"
             "print(r.get('tests'), r.get('failures'), r.get('skipped'))\n"
             "for c in r.iter('testcase'):\n"
             "  f = c.find('failure'); s = c.find('skipped')\n"
             "  print(c.get('classname') + '|' + c.get('name') + '|' +\n"
             "        (f.get('message') if f is not None else '') + '|' +\n"
             "        ('skipped' if s is not None else ''))\n");
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + xml.string() + " 2>&1";
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return "(python3 did not start)";
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  ::pclose(pipe);
  return out;
}

}  // namespace gyrorig::testing
