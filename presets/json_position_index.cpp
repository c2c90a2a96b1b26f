#include "presets/json_position_index.hpp"

#include "core/support/utf8.hpp"

#include <charconv>
#include <cstdint>
#include <system_error>

namespace phonglab::detail {
namespace {

constexpr std::size_t kMaxObjectMembers = 4096;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Whether a JSON number token that std::from_chars called out of range is too large (rather
// than too small, which nlohmann reads as 0 or a denormal): the sign of its decimal exponent.
bool is_overflow(std::string_view token) {
    std::size_t i = 0;
    if (i < token.size() && token[i] == '-') ++i;
    long long exponent = -1;  // of the first significant digit
    bool found = false;
    long long integer_digits = 0;
    for (; i < token.size() && is_digit(token[i]); ++i) {
        if (!found && token[i] != '0') found = true;
        if (found) ++integer_digits;
    }
    if (found) exponent = integer_digits - 1;
    if (i < token.size() && token[i] == '.') {
        ++i;
        long long position = -1;
        for (; i < token.size() && is_digit(token[i]); ++i, --position) {
            if (!found && token[i] != '0') {
                found = true;
                exponent = position;
            }
        }
    }
    if (!found) return false;  // zero
    if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
        ++i;
        bool negative = false;
        if (i < token.size() && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
        long long e = 0;
        for (; i < token.size() && is_digit(token[i]); ++i) {
            if (e < 1'000'000'000) e = e * 10 + (token[i] - '0');
        }
        exponent += negative ? -e : e;
    }
    return exponent >= 0;
}

}  // namespace

class JsonScanner {
public:
    explicit JsonScanner(JsonPositionIndex& index) : index_(index), text_(index.text_) {}

    void run() {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // nlohmann skips a BOM too
        skip_whitespace();
        value("", 0, kNoPosition);
    }

private:
    bool at_end() const { return pos_ >= text_.size(); }
    char peek() const { return at_end() ? '\0' : text_[pos_]; }

    void skip_whitespace() {
        while (!at_end()) {
            const char c = text_[pos_];
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return;
            ++pos_;
        }
    }

    // Records the value at `pointer` and moves past it.
    void value(const std::string& pointer, int depth, std::size_t key_begin) {
        JsonSpan span;
        span.begin = pos_;
        span.key_begin = key_begin;
        const char c = peek();
        if ((c == '{' || c == '[') && depth >= JsonPositionIndex::kMaxDepth) {
            skip_value(pointer);
        } else if (c == '{') {
            object(pointer, depth);
        } else if (c == '[') {
            array(pointer, depth);
        } else {
            scalar(pointer);
        }
        span.end = pos_;
        // Stored after the children, so a key that repeats keeps its last value, as nlohmann does.
        if (ok_ || span.end > span.begin) index_.spans_[pointer] = span;
    }

    void object(const std::string& pointer, int depth) {
        ++pos_;  // '{'
        skip_whitespace();
        if (peek() == '}') {
            ++pos_;
            return;
        }
        std::unordered_map<std::string, std::size_t> seen;  // key -> where it first appeared
        std::size_t members = 0;
        while (ok_) {
            skip_whitespace();
            if (peek() != '"') return fail();
            const std::size_t key_begin = pos_;
            std::string key;
            if (!string(&key)) return;
            skip_whitespace();
            if (peek() != ':') return fail();
            ++pos_;
            skip_whitespace();
            const std::string child = pointer + "/" + escape_pointer_segment(key);
            if (++members > kMaxObjectMembers) {
                skip_value(pointer);
            } else {
                if (auto [it, inserted] = seen.try_emplace(key, key_begin); !inserted) {
                    index_.duplicates_.push_back(JsonDuplicateKey{child, it->second, key_begin});
                }
                value(child, depth + 1, key_begin);
            }
            if (!ok_) return;
            skip_whitespace();
            if (peek() == ',') {
                ++pos_;
            } else if (peek() == '}') {
                ++pos_;
                return;
            } else {
                return fail();
            }
        }
    }

    void array(const std::string& pointer, int depth) {
        ++pos_;  // '['
        skip_whitespace();
        if (peek() == ']') {
            ++pos_;
            return;
        }
        for (std::size_t i = 0; ok_; ++i) {
            skip_whitespace();
            if (i < JsonPositionIndex::kMaxArrayElements) {
                value(pointer + "/" + std::to_string(i), depth + 1, kNoPosition);
            } else {
                skip_value(pointer);
            }
            if (!ok_) return;
            skip_whitespace();
            if (peek() == ',') {
                ++pos_;
            } else if (peek() == ']') {
                ++pos_;
                return;
            } else {
                return fail();
            }
        }
    }

    void scalar(const std::string& pointer) {
        const char c = peek();
        if (c == '"') {
            string(nullptr);
        } else if (c == '-' || is_digit(c)) {
            number(pointer);
        } else if (!literal("true") && !literal("false") && !literal("null")) {
            fail();
        }
    }

    bool literal(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) return false;
        pos_ += word.size();
        return true;
    }

    // Moves past a string; decodes it into `out` when given. False (and stops) when it is not one.
    bool string(std::string* out) {
        ++pos_;  // '"'
        while (!at_end()) {
            const char c = text_[pos_];
            if (c == '"') {
                ++pos_;
                return true;
            }
            if (static_cast<unsigned char>(c) < 0x20) break;
            if (c != '\\') {
                if (out) out->push_back(c);
                ++pos_;
                continue;
            }
            if (pos_ + 1 >= text_.size()) break;
            const char e = text_[pos_ + 1];
            pos_ += 2;
            switch (e) {
                case '"': case '\\': case '/':
                    if (out) out->push_back(e);
                    continue;
                case 'b': if (out) out->push_back('\b'); continue;
                case 'f': if (out) out->push_back('\f'); continue;
                case 'n': if (out) out->push_back('\n'); continue;
                case 'r': if (out) out->push_back('\r'); continue;
                case 't': if (out) out->push_back('\t'); continue;
                case 'u': break;
                default: fail(); return false;
            }
            std::uint32_t unit = 0;
            if (!hex4(unit)) break;
            if (unit >= 0xD800 && unit <= 0xDBFF && text_.substr(pos_, 2) == "\\u") {
                const std::size_t save = pos_;
                pos_ += 2;
                std::uint32_t low = 0;
                if (hex4(low) && low >= 0xDC00 && low <= 0xDFFF) {
                    unit = 0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00);
                } else {
                    pos_ = save;
                }
            }
            if (out) append_utf8(*out, unit);
        }
        fail();
        return false;
    }

    bool hex4(std::uint32_t& unit) {
        if (pos_ + 4 > text_.size()) return false;
        for (int i = 0; i < 4; ++i) {
            const int h = hex_value(text_[pos_ + static_cast<std::size_t>(i)]);
            if (h < 0) return false;
            unit = unit * 16 + static_cast<std::uint32_t>(h);
        }
        pos_ += 4;
        return true;
    }

    void number(const std::string& pointer) {
        const std::size_t begin = pos_;
        if (peek() == '-') ++pos_;
        if (!is_digit(peek())) return fail();
        while (is_digit(peek())) ++pos_;
        if (peek() == '.') {
            ++pos_;
            if (!is_digit(peek())) return fail();
            while (is_digit(peek())) ++pos_;
        }
        if (peek() == 'e' || peek() == 'E') {
            ++pos_;
            if (peek() == '+' || peek() == '-') ++pos_;
            if (!is_digit(peek())) return fail();
            while (is_digit(peek())) ++pos_;
        }
        const std::string_view token = text_.substr(begin, pos_ - begin);
        double value = 0.0;
        const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
        if (result.ec == std::errc::result_out_of_range && is_overflow(token)) {
            index_.overflow_ = JsonOverflow{pointer, JsonSpan{begin, pos_, kNoPosition}};
            ok_ = false;  // nlohmann stopped here too; nothing after it was read
        }
    }

    // Moves past one value without indexing what is inside (numbers are still checked for
    // overflow, attributed to `owner`). Iterative: any depth of nesting is fine.
    void skip_value(const std::string& owner) {
        int nesting = 0;
        do {
            if (at_end()) return fail();
            const char c = text_[pos_];
            if (c == '"') {
                if (!string(nullptr)) return;
            } else if (c == '{' || c == '[') {
                ++nesting;
                ++pos_;
            } else if (c == '}' || c == ']') {
                --nesting;
                ++pos_;
            } else if (c == '-' || is_digit(c)) {
                number(owner);
                if (!ok_) return;
            } else if (c == 't' || c == 'f' || c == 'n') {
                if (!literal("true") && !literal("false") && !literal("null")) return fail();
            } else {
                ++pos_;  // whitespace, ',' and ':'
            }
        } while (nesting > 0);
    }

    void fail() { ok_ = false; }

    JsonPositionIndex& index_;
    std::string_view text_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

JsonPositionIndex::JsonPositionIndex(std::string_view text) : text_(text) {
    JsonScanner(*this).run();
}

const JsonSpan* JsonPositionIndex::find(const std::string& pointer) const {
    const auto it = spans_.find(pointer);
    return it == spans_.end() ? nullptr : &it->second;
}

std::string_view JsonPositionIndex::token(const JsonSpan& span) const {
    if (span.begin >= text_.size() || span.end > text_.size() || span.end < span.begin) return {};
    return text_.substr(span.begin, span.end - span.begin);
}

std::string escape_pointer_segment(std::string_view key) {
    std::string out;
    out.reserve(key.size());
    for (const char c : key) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out.push_back(c);
        }
    }
    return out;
}

std::string line_column(std::string_view text, std::size_t offset) {
    std::size_t line = 1, column = 1;
    std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" && offset >= 3 ? 3 : 0;
    for (; i < offset && i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            column = 1;
        } else if ((c & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace phonglab::detail
