#pragma once
#include <fstream>
#include <string>

namespace rockdem {

// The run's log.txt: every phase start and end, rebuild counts, stage timings, warnings. Lines are flushed
// so that a killed run still leaves what happened.
class Logger {
 public:
  void open(const std::string& path, bool append = false) { file_.open(path, append ? std::ios::app : std::ios::trunc); }
  void set_echo(bool echo) { echo_ = echo; }
  void line(const std::string& text);
  void warn(const std::string& text) { line("warning: " + text); }

 private:
  std::ofstream file_;
  bool echo_ = false;
};

}  // namespace rockdem
