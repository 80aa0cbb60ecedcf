#include "cli/help_formatter.h"

#include <memory>
#include <sstream>
#include <vector>

namespace bvhlab::cli {

namespace {

constexpr std::size_t kOptionColumn = 26;

std::vector<std::string> words_of(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

/* The words of `paragraph` as lines of at most `room` columns (a longer word has its own). */
std::vector<std::string> fill(std::string_view paragraph, std::size_t room) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& w : words_of(paragraph)) {
    if (!line.empty() && line.size() + 1 + w.size() > room) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::string wrap(std::string_view text, std::size_t indent, std::size_t width) {
  const std::string pad(indent, ' ');
  const std::size_t room = width > indent + 20 ? width - indent : 20;
  std::string out, paragraph;
  const auto flush = [&] {
    for (const std::string& line : fill(paragraph, room)) out += pad + line + "\n";
    paragraph.clear();
  };
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == ' ') {
      flush();
      out += line.empty() ? "\n" : pad + line + "\n";
    } else {
      paragraph += " " + line;
    }
  }
  flush();
  return out;
}

std::string hanging(std::string_view left, std::string_view text, std::size_t column,
                    std::size_t width) {
  std::string out(left);
  const std::vector<std::string> lines = fill(text, width - column);
  if (lines.empty()) return out + "\n";
  if (out.size() + 1 > column) {
    out += "\n";
    out.append(column, ' ');
  } else {
    out.append(column - out.size(), ' ');
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += std::string(column, ' ');
    out += lines[i] + "\n";
  }
  return out;
}

WrappedFormatter::WrappedFormatter() {
  column_width(kOptionColumn);
}

std::string WrappedFormatter::make_option(const CLI::Option* opt, bool is_positional) const {
  return hanging("  " + make_option_name(opt, is_positional) + make_option_opts(opt),
                 make_option_desc(opt), get_column_width());
}

std::string WrappedFormatter::make_description(const CLI::App* app) const {
  const std::string text = app->get_description();
  return text.empty() ? "" : wrap(text) + "\n";
}

std::string WrappedFormatter::make_footer(const CLI::App* app) const {
  const std::string text = app->get_footer();
  return text.empty() ? "" : wrap(text);
}

void use_wrapped_help(CLI::App& app) {
  app.formatter(std::make_shared<WrappedFormatter>());
}

}  // namespace bvhlab::cli
