#pragma once
// CLI11's help, wrapped at 80 columns: each option's name and value on the left, its
// description in a column beside it, continued under itself; the description and the footer
// wrapped as paragraphs.

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>
#include <string_view>

namespace bvhlab::cli {

inline constexpr std::size_t kHelpWidth = 80;

/* `text` wrapped at `width` columns, every line indented by `indent` spaces; a blank line stays
   a paragraph break and a line starting with a space is kept as it is. */
std::string wrap(std::string_view text, std::size_t indent = 0, std::size_t width = kHelpWidth);

/* `left`, then `text` wrapped in the column from `column` to `width`; on the next line when
   `left` reaches into that column. */
std::string hanging(std::string_view left, std::string_view text, std::size_t column,
                    std::size_t width = kHelpWidth);

class WrappedFormatter : public CLI::Formatter {
 public:
  WrappedFormatter();
  std::string make_option(const CLI::Option* opt, bool is_positional) const override;
  std::string make_description(const CLI::App* app) const override;
  std::string make_footer(const CLI::App* app) const override;
};

/* An app whose help is wrapped at 80 columns. */
void use_wrapped_help(CLI::App& app);

}  // namespace bvhlab::cli
