#pragma once
// A CSV file written whole or not at all: rows go to NAME.part, finish() renames it.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rockdem {

class CsvWriter {
 public:
  void open(const std::string& path, const std::vector<std::string>& header) {
    path_ = path;
    out_.open(path + ".part");
    for (size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << header[i];
    out_ << '\n';
  }
  // Continues a file a checkpoint left: everything after `bytes` (rows past the checkpoint) is dropped.
  void reopen(const std::string& path, uint64_t bytes) {
    path_ = path;
    std::filesystem::resize_file(path + ".part", bytes);
    out_.open(path + ".part", std::ios::app);
  }
  uint64_t bytes() {
    out_.flush();
    return uint64_t(out_.tellp());
  }
  bool is_open() const { return out_.is_open(); }
  std::ofstream& row() { return out_; }
  void finish() {
    if (!out_.is_open()) return;
    out_.close();
    std::filesystem::rename(path_ + ".part", path_);
  }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace rockdem
