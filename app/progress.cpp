#include "app/progress.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace ms::cli {

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), tty_(::isatty(2)) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fprintf(stderr, "\n");
}

void ProgressBar::update(int done, int total, const std::string& item) {
  if (!tty_ || total <= 0) return;
  const int width = 30;
  int filled = int(double(done) / total * width);
  std::string bar(size_t(filled), '#');
  bar.resize(width, '.');
  std::string name = std::filesystem::path(item).filename().string();
  if (name.size() > 36) name = name.substr(0, 33) + "...";
  std::fprintf(stderr, "\r%s [%s] %d/%d %-36s", label_.c_str(), bar.c_str(), done, total, name.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace ms::cli
