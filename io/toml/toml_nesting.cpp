#include "toml/toml_nesting.hpp"

#include <vector>

namespace versor::io::detail {

namespace {
class Scanner {
public:
    Scanner(std::string_view text, std::size_t maxDepth) : text_(text), max_(maxDepth) {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // a UTF-8 byte order mark, which TOML allows
    }

    std::optional<TextProblem> run() {
        while (i_ < text_.size()) {
            if (static_cast<unsigned char>(text_[i_]) >= 0x80) return TextProblem{position_, TextProblem::NonAsciiOutsideString};
            if (lineStart_ && brackets_.empty()) {
                skipBlanks();
                if (i_ < text_.size() && text_[i_] == '[') {
                    if (header()) return found_;
                    continue;
                }
                lineStart_ = false;
                keyMode_ = true;
                keyParts_ = 1;
                continue;
            }
            const char c = text_[i_];
            if (c == '\n') {
                advance();
                if (brackets_.empty()) lineStart_ = true;
                continue;
            }
            if (c == '#') {
                while (i_ < text_.size() && text_[i_] != '\n') advance();
                continue;
            }
            if ((c == '"' || c == '\'') && startsString()) {
                skipString();
                if (found_) return found_;
                continue;
            }
            if (keyMode_) {
                if (c == '.') ++keyParts_;
                if (c == '=') {
                    if (tooDeep(headerParts_ + brackets_.size() + keyParts_)) return found_;
                    keyMode_ = false;
                }
                advance();
                continue;
            }
            if (c == '[' || c == '{') {
                brackets_.push_back(c);
                if (tooDeep(headerParts_ + brackets_.size())) return found_;
                if (c == '{') keyMode_ = true, keyParts_ = 1;
            } else if ((c == ']' || c == '}') && !brackets_.empty()) {
                brackets_.pop_back();
            } else if (c == ',' && !brackets_.empty() && brackets_.back() == '{') {
                keyMode_ = true, keyParts_ = 1;
            }
            advance();
        }
        return std::nullopt;
    }

private:
    // A quote opens a string only where a token may begin, as the parser
    // sees it: in "z=6'é" the quote ends the number badly and é is outside
    // any string (the parser then tests it as whitespace).
    bool startsString() const {
        if (i_ == 0) return true;
        switch (text_[i_ - 1]) {
            case ' ': case '\t': case '\n': case '\r': case '=': case '[': case '{': case ',': case '.': return true;
            default: return false;
        }
    }

    void advance() {
        if (text_[i_] == '\n') ++position_.line, position_.column = 1;
        else ++position_.column;
        ++i_;
    }

    void skipBlanks() {
        while (i_ < text_.size() && (text_[i_] == ' ' || text_[i_] == '\t' || text_[i_] == '\r' || text_[i_] == '\n')) advance();
    }

    bool tooDeep(std::size_t depth) {
        if (depth <= max_) return false;
        found_ = TextProblem{position_, TextProblem::TooDeep};
        return true;
    }

    // [a.b.c] or [[a.b.c]]: its parts are the depth of the keys below it.
    bool header() {
        advance();
        std::size_t parts = 1;
        while (i_ < text_.size() && text_[i_] != ']' && text_[i_] != '\n') {
            if ((text_[i_] == '"' || text_[i_] == '\'') && startsString()) {
                skipString();
                if (found_) return true;
                continue;
            }
            if (static_cast<unsigned char>(text_[i_]) >= 0x80) {
                found_ = TextProblem{position_, TextProblem::NonAsciiOutsideString};
                return true;
            }
            if (text_[i_] == '.' && ++parts > max_) return tooDeep(parts);
            advance();
        }
        headerParts_ = parts;
        lineStart_ = false;
        keyMode_ = false;  // the rest of the line holds only ']' and a comment
        return false;
    }

    // At a backslash in a basic string: toml++ 3.3.0 tests the character
    // after it (past spaces and tabs, and for a line-ending backslash past
    // the whitespace and newlines it trims) with a function that reaches
    // __builtin_unreachable() for some non-ASCII characters. True (with
    // found_ set) when that character is not ASCII; no valid escape begins
    // with one, and the rare valid file that puts one right after a
    // line-ending backslash is better refused than undefined behaviour.
    bool nonAsciiAfterBackslash() {
        std::size_t j = i_ + 1;
        while (j < text_.size() && (text_[j] == ' ' || text_[j] == '\t' || text_[j] == '\r')) ++j;
        if (j < text_.size() && text_[j] == '\n')
            while (j < text_.size() && (text_[j] == ' ' || text_[j] == '\t' || text_[j] == '\r' || text_[j] == '\n')) ++j;
        if (j >= text_.size() || static_cast<unsigned char>(text_[j]) < 0x80) return false;
        while (i_ < j) advance();
        found_ = TextProblem{position_, TextProblem::NonAsciiAfterBackslash};
        return true;
    }

    // Basic and literal strings, single- and multi-line; a string left open
    // runs to the end of its line (or of the text, when multi-line).
    void skipString() {
        const char quote = text_[i_];
        const bool multiLine = text_.substr(i_, 3) == std::string_view(quote == '"' ? "\"\"\"" : "'''");
        for (int k = 0; k < (multiLine ? 3 : 1); ++k) advance();
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (c == '\\' && quote == '"' && i_ + 1 < text_.size()) {
                if (nonAsciiAfterBackslash()) return;
                advance();
                advance();
                continue;
            }
            if (c == '\n' && !multiLine) return;
            if (c == quote && (!multiLine || text_.substr(i_, 3) == std::string_view(quote == '"' ? "\"\"\"" : "'''"))) {
                for (int k = 0; k < (multiLine ? 3 : 1); ++k) advance();
                return;
            }
            advance();
        }
    }

    std::string_view text_;
    std::size_t max_;
    std::size_t i_ = 0;
    TextPosition position_;
    std::optional<TextProblem> found_;
    std::vector<char> brackets_;  // open arrays '[' and inline tables '{'
    bool lineStart_ = true, keyMode_ = false;
    std::size_t keyParts_ = 1, headerParts_ = 0;
};
}  // namespace

std::optional<TextProblem> findTextProblem(std::string_view text, std::size_t maxDepth) {
    return Scanner(text, maxDepth).run();
}

}  // namespace versor::io::detail
