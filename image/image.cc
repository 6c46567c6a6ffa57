#include "image/image.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace ukemi {

namespace {

/// A 3×5 font: rows top to bottom, '#' a dot. Letters have one case.
const std::map<char, const char*>& Font() {
  static const std::map<char, const char*> kFont = {
      {'0',
       "###"
       "#.#"
       "#.#"
       "#.#"
       "###"},
      {'1',
       ".#."
       "##."
       ".#."
       ".#."
       "###"},
      {'2',
       "###"
       "..#"
       "###"
       "#.."
       "###"},
      {'3',
       "###"
       "..#"
       ".##"
       "..#"
       "###"},
      {'4',
       "#.#"
       "#.#"
       "###"
       "..#"
       "..#"},
      {'5',
       "###"
       "#.."
       "###"
       "..#"
       "###"},
      {'6',
       "###"
       "#.."
       "###"
       "#.#"
       "###"},
      {'7',
       "###"
       "..#"
       ".#."
       ".#."
       ".#."},
      {'8',
       "###"
       "#.#"
       "###"
       "#.#"
       "###"},
      {'9',
       "###"
       "#.#"
       "###"
       "..#"
       "###"},
      {'A',
       ".#."
       "#.#"
       "###"
       "#.#"
       "#.#"},
      {'B',
       "##."
       "#.#"
       "##."
       "#.#"
       "##."},
      {'C',
       ".##"
       "#.."
       "#.."
       "#.."
       ".##"},
      {'D',
       "##."
       "#.#"
       "#.#"
       "#.#"
       "##."},
      {'E',
       "###"
       "#.."
       "##."
       "#.."
       "###"},
      {'F',
       "###"
       "#.."
       "##."
       "#.."
       "#.."},
      {'G',
       ".##"
       "#.."
       "#.#"
       "#.#"
       ".##"},
      {'H',
       "#.#"
       "#.#"
       "###"
       "#.#"
       "#.#"},
      {'I',
       "###"
       ".#."
       ".#."
       ".#."
       "###"},
      {'J',
       "..#"
       "..#"
       "..#"
       "#.#"
       ".#."},
      {'K',
       "#.#"
       "#.#"
       "##."
       "#.#"
       "#.#"},
      {'L',
       "#.."
       "#.."
       "#.."
       "#.."
       "###"},
      {'M',
       "#.#"
       "###"
       "###"
       "#.#"
       "#.#"},
      {'N',
       "##."
       "#.#"
       "#.#"
       "#.#"
       "#.#"},
      {'O',
       ".#."
       "#.#"
       "#.#"
       "#.#"
       ".#."},
      {'P',
       "##."
       "#.#"
       "##."
       "#.."
       "#.."},
      {'Q',
       ".#."
       "#.#"
       "#.#"
       "##."
       ".##"},
      {'R',
       "##."
       "#.#"
       "##."
       "#.#"
       "#.#"},
      {'S',
       ".##"
       "#.."
       ".#."
       "..#"
       "##."},
      {'T',
       "###"
       ".#."
       ".#."
       ".#."
       ".#."},
      {'U',
       "#.#"
       "#.#"
       "#.#"
       "#.#"
       "###"},
      {'V',
       "#.#"
       "#.#"
       "#.#"
       "#.#"
       ".#."},
      {'W',
       "#.#"
       "#.#"
       "###"
       "###"
       "#.#"},
      {'X',
       "#.#"
       "#.#"
       ".#."
       "#.#"
       "#.#"},
      {'Y',
       "#.#"
       "#.#"
       ".#."
       ".#."
       ".#."},
      {'Z',
       "###"
       "..#"
       ".#."
       "#.."
       "###"},
      {'.',
       "..."
       "..."
       "..."
       "..."
       ".#."},
      {',',
       "..."
       "..."
       "..."
       ".#."
       "#.."},
      {'-',
       "..."
       "..."
       "###"
       "..."
       "..."},
      {'+',
       "..."
       ".#."
       "###"
       ".#."
       "..."},
      {'_',
       "..."
       "..."
       "..."
       "..."
       "###"},
      {'/',
       "..#"
       "..#"
       ".#."
       "#.."
       "#.."},
      {'^',
       ".#."
       "#.#"
       "..."
       "..."
       "..."},
      {'*',
       "..."
       "#.#"
       ".#."
       "#.#"
       "..."},
      {':',
       "..."
       ".#."
       "..."
       ".#."
       "..."},
      {'=',
       "..."
       "###"
       "..."
       "###"
       "..."},
      {'(',
       "..#"
       ".#."
       ".#."
       ".#."
       "..#"},
      {')',
       "#.."
       ".#."
       ".#."
       ".#."
       "#.."},
      {'[',
       ".##"
       ".#."
       ".#."
       ".#."
       ".##"},
      {']',
       "##."
       ".#."
       ".#."
       ".#."
       "##."},
      {'<',
       "..#"
       ".#."
       "#.."
       ".#."
       "..#"},
      {'>',
       "#.."
       ".#."
       "..#"
       ".#."
       "#.."},
      {'?',
       "###"
       "..#"
       ".#."
       "..."
       ".#."},
  };
  return kFont;
}

}  // namespace

Image::Image(int width, int height, Rgb background)
    : width_(std::max(1, width)), height_(std::max(1, height)) {
  pixels_.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3);
  for (size_t i = 0; i < pixels_.size(); i += 3)
    std::copy(background.begin(), background.end(), pixels_.begin() + static_cast<long>(i));
}

void Image::Fill(int x, int y, int w, int h, Rgb color) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + w), y1 = std::min(height_, y + h);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) {
      const size_t i =
          (static_cast<size_t>(yy) * static_cast<size_t>(width_) + static_cast<size_t>(xx)) * 3;
      pixels_[i] = color[0];
      pixels_[i + 1] = color[1];
      pixels_[i + 2] = color[2];
    }
}

int Image::TextWidth(const std::string& text, int scale) {
  return static_cast<int>(text.size()) * 4 * scale;
}

void Image::Text(int x, int y, const std::string& text, Rgb color, int scale) {
  for (size_t k = 0; k < text.size(); ++k) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[k])));
    const auto it = Font().find(c);
    if (it == Font().end()) continue;  // A blank, or a character the font lacks.
    const int left = x + static_cast<int>(k) * 4 * scale;
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col)
        if (it->second[row * 3 + col] == '#')
          Fill(left + col * scale, y + row * scale, scale, scale, color);
  }
}

}  // namespace ukemi
