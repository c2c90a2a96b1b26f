// Where things are in a JSON text: for every JSON pointer, the byte range of its value (and of
// its key, for object members). nlohmann::json parses presets; it gives no positions for values,
// so this small scanner walks the same text once, only to say where a field is when a message
// names it. It is not a validating parser: on anything that is not JSON it stops, keeping what it
// has indexed so far.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace phonglab::detail {

inline constexpr std::size_t kNoPosition = static_cast<std::size_t>(-1);

struct JsonSpan {
    std::size_t begin = kNoPosition;      // first byte of the value
    std::size_t end = kNoPosition;        // one past its last byte
    std::size_t key_begin = kNoPosition;  // the opening quote of its key (object members only)
};

struct JsonDuplicateKey {
    std::string pointer;
    std::size_t first_key = kNoPosition;   // where the key first appears
    std::size_t second_key = kNoPosition;  // where it appears again
};

struct JsonOverflow {
    std::string pointer;  // of the number, or of its deepest indexed container
    JsonSpan span;        // of the number token
};

class JsonPositionIndex {
public:
    // Values nested deeper than this, and array elements past this index, are skipped (not
    // indexed); presets only ask about shallow ones. Bounds the memory a hostile file can cost.
    static constexpr int kMaxDepth = 8;
    static constexpr std::size_t kMaxArrayElements = 64;

    explicit JsonPositionIndex(std::string_view text);

    // The span of the value at `pointer` ("" is the document), or nullptr.
    const JsonSpan* find(const std::string& pointer) const;
    // The text of a span's value.
    std::string_view token(const JsonSpan& span) const;

    // Keys that appear twice in one object, in the order of their second appearance.
    const std::vector<JsonDuplicateKey>& duplicates() const { return duplicates_; }
    // The first number whose magnitude does not fit a double (1e400), if any. Scanning stops
    // there.
    const std::optional<JsonOverflow>& overflow() const { return overflow_; }

private:
    friend class JsonScanner;
    std::string_view text_;
    std::unordered_map<std::string, JsonSpan> spans_;
    std::vector<JsonDuplicateKey> duplicates_;
    std::optional<JsonOverflow> overflow_;
};

// "~" -> "~0", "/" -> "~1" (RFC 6901), so that any key can be one segment of a pointer.
std::string escape_pointer_segment(std::string_view key);

// "LINE:COLUMN", both 1-based, of a byte offset; the column counts characters (UTF-8 code
// points), and a leading byte order mark is not a column.
std::string line_column(std::string_view text, std::size_t offset);

}  // namespace phonglab::detail
