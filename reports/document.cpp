#include "reports/document.hpp"

namespace magpend::report {

Text::Text(std::string plain) { Add(std::move(plain)); }

Text::Text(const char* plain) { Add(plain); }

Text& Text::Add(std::string text, unsigned style) {
  if (!text.empty() || style != kPlain)
    runs_.push_back(Run{.text = std::move(text), .style = style});
  return *this;
}

Text& Text::Link(std::string href, std::string text, unsigned style) {
  runs_.push_back(Run{.text = std::move(text), .style = style, .href = std::move(href)});
  return *this;
}

Text& Text::Verdict(std::string verdict) {
  runs_.push_back(Run{.text = std::move(verdict), .mark = Mark::kVerdict});
  return *this;
}

Text& Text::Badge(std::string text) {
  runs_.push_back(Run{.text = std::move(text), .mark = Mark::kBadge});
  return *this;
}

Text& Text::Quiet(std::string text) {
  runs_.push_back(Run{.text = std::move(text), .mark = Mark::kQuiet});
  return *this;
}

Text& Text::Alert(std::string text) {
  runs_.push_back(Run{.text = std::move(text), .mark = Mark::kAlert});
  return *this;
}

Text& Text::Break() {
  runs_.push_back(Run{.mark = Mark::kBreak});
  return *this;
}

Text& Text::Append(const Text& text, Media media) {
  for (Run run : text.runs_) {
    if (media != Media::kBoth) {
      if (run.media != Media::kBoth && run.media != media) continue;
      run.media = media;
    }
    runs_.push_back(std::move(run));
  }
  return *this;
}

std::string Text::Plain(Media media) const {
  std::string out;
  for (const Run& run : runs_)
    if (media == Media::kBoth || Shown(run.media, media)) out += run.text;
  return out;
}

std::vector<Run> Visible(const Text& text, Media medium) {
  std::vector<Run> out;
  for (const Run& run : text.runs()) {
    if (!Shown(run.media, medium)) continue;
    if (!out.empty() && run.mark == Mark::kNone && out.back().mark == Mark::kNone &&
        run.style == out.back().style && run.href == out.back().href)
      out.back().text += run.text;
    else
      out.push_back(run);
  }
  return out;
}

Text Scripted(std::string_view notation) {
  Text text;
  std::size_t i = 0;  // start of the text not yet added
  for (std::size_t at = 0; at + 1 < notation.size(); ++at) {
    if ((notation[at] != '_' && notation[at] != '^') || notation[at + 1] != '{') continue;
    const std::size_t close = notation.find('}', at);
    if (close == std::string_view::npos) break;
    text.Add(std::string(notation.substr(i, at - i)));
    text.Add(std::string(notation.substr(at + 2, close - at - 2)),
             notation[at] == '_' ? kSub : kSup);
    i = close + 1;
    at = close;
  }
  text.Add(std::string(notation.substr(i)));
  return text;
}

}  // namespace magpend::report
