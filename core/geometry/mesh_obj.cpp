#include "core/geometry/mesh_obj.hpp"

#include "core/support/file_read.hpp"
#include "core/support/utf8.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

// [SECTION] index
//   Reading       ObjReader: the file through InputFile, line by line, reporting progress
//   Numbers       strict floats and indices, with the messages that quote them
//   Materials     the files mtllib names, read through InputFile
//   Parsing       ParsedObj: v, vt, vn, f (and o g s usemtl mtllib l p passed over)
//   Triangulation quads as before, convex polygons as fans, others by ear clipping
//   load_obj      triangles, normals, vertices
//   ObjLoadJob

namespace phonglab {

namespace {

namespace fs = std::filesystem;

// The shares of a load its progress reports give: parsing the file (by bytes read) up to
// kParsed, the triangles up to kTriangulated, the vertices (normals, welding) up to 1.
constexpr double kParsed = 0.6, kTriangulated = 0.75;

// Bytes of a file quoted in a message: escaped, and cut so that a message stays one short line.
constexpr std::size_t kQuoted = 60;

std::string quoted(std::string_view text) { return "\"" + printable_field(text, kQuoted) + "\""; }

// =============================================================================================
// [SECTION] Reading
// =============================================================================================

// The lines of an open file, read in chunks of 64 KiB through InputFile (which holds it to its
// size limit), telling `progress` how far it has got (the first 60% of a load) about every 1%.
// A line is as long as it is: it stays in the buffer, which grows to hold it.
class ObjReader {
public:
    ObjReader(InputFile& file, const ObjProgress& progress)
        : file_(file),
          progress_(progress),
          size_(file.size()),
          step_(std::max<std::uintmax_t>(file.size() / 100, kChunk)),
          buffer_(kInitialBuffer) {}

    // The next line, without its end ("\n" or "\r\n"); false at the end of the file, on a read
    // error (error() says what) or when the progress callback cancelled the load.
    bool next(std::string_view& line) {
        for (;;) {
            const char* start = buffer_.data() + begin_;
            if (const void* nl = std::memchr(start + scanned_, '\n', end_ - begin_ - scanned_)) {
                const std::size_t length = std::size_t(static_cast<const char*>(nl) - start);
                line = std::string_view{start, length};
                begin_ += length + 1;
                scanned_ = 0;
                if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
                return true;
            }
            scanned_ = end_ - begin_;
            if (at_end_) {
                if (begin_ == end_) return false;
                line = std::string_view{start, end_ - begin_};
                begin_ = end_;
                scanned_ = 0;
                if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
                return true;
            }
            if (!fill()) return false;
        }
    }

    bool cancelled() const { return cancelled_; }
    const std::string& error() const { return error_; }

private:
    static constexpr std::size_t kChunk = 1 << 16;
    static constexpr std::size_t kInitialBuffer = 1 << 20;

    // Reads the next chunk behind what is buffered: false on an error or a cancel.
    bool fill() {
        if (buffer_.size() - end_ < kChunk) {
            // Keep only the line being read, at the front; grow when it fills half the buffer.
            std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
            end_ -= begin_;
            begin_ = 0;
            if (buffer_.size() - end_ < kChunk || end_ > buffer_.size() / 2) {
                buffer_.resize(buffer_.size() * 2);
            }
        }
        const long long got = file_.read(buffer_.data() + end_, kChunk);
        if (got < 0) {
            error_ = file_.error();
            return false;
        }
        if (got == 0) {
            at_end_ = true;
            return true;
        }
        end_ += std::size_t(got);
        read_ += std::uintmax_t(got);
        if (progress_ && size_ > 0 && read_ >= next_report_) {
            next_report_ = read_ + step_;
            if (!progress_(kParsed * double(std::min(read_, size_)) / double(size_))) {
                cancelled_ = true;
                return false;
            }
        }
        return true;
    }

    InputFile& file_;
    const ObjProgress& progress_;
    std::uintmax_t size_, step_, read_ = 0, next_report_ = 0;
    std::vector<char> buffer_;
    std::size_t begin_ = 0, end_ = 0, scanned_ = 0;  // the unread bytes; of them, known not '\n'
    bool at_end_ = false, cancelled_ = false;
    std::string error_;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The words of a line, up to the end or a '#' that starts one (a comment).
class Words {
public:
    explicit Words(std::string_view line) : rest_(line) {}
    bool next(std::string_view& word) {
        std::size_t i = 0;
        while (i < rest_.size() && is_space(rest_[i])) ++i;
        if (i == rest_.size() || rest_[i] == '#') return false;
        std::size_t end = i;
        while (end < rest_.size() && !is_space(rest_[end])) ++end;
        word = rest_.substr(i, end - i);
        rest_.remove_prefix(end);
        return true;
    }
    std::string_view rest() const { return rest_; }

private:
    std::string_view rest_;
};

// =============================================================================================
// [SECTION] Numbers
// =============================================================================================

// `text` as a finite float, or why not ("\"abc\" is not a number").
bool parse_float(std::string_view text, float& value, std::string& why) {
    std::string_view digits = text;
    if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-') digits.remove_prefix(1);
    const char* first = digits.data();
    const char* last = first + digits.size();
    const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
    const bool out_of_range = ec == std::errc::result_out_of_range;
    if (end != last || digits.empty() || (ec != std::errc{} && !out_of_range)) {
        why = quoted(text) + " is not a number";
        return false;
    }
    if (out_of_range) {
        // Too large for a float, or so small it is zero (which is fine).
        double wide = 0.0;
        if (std::from_chars(first, last, wide, std::chars_format::general).ec != std::errc{}) {
            wide = std::strtod(std::string(digits).c_str(), nullptr);  // +-HUGE_VAL or about 0
        }
        if (std::abs(wide) > 1.0) {
            why = quoted(text) + " is too large for a float (at most 3.4e38)";
            return false;
        }
        value = std::signbit(wide) ? -0.0f : 0.0f;
        return true;
    }
    if (!std::isfinite(value)) {
        why = quoted(text) + " is not a finite number";
        return false;
    }
    return true;
}

// The numbers after a keyword: at most `max` of them parsed into `out` (more are only counted);
// false with `why` at the first that is not a finite float.
bool parse_floats(Words& words, float* out, std::size_t max, std::size_t& count, std::string& why) {
    count = 0;
    std::string_view word;
    float ignored = 0.0f;
    while (words.next(word)) {
        if (!parse_float(word, count < max ? out[count] : ignored, why)) return false;
        ++count;
    }
    return true;
}

// An OBJ index: a non-zero integer that fits an int ("+5" and "-3" too).
bool parse_index(std::string_view text, int& value) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return !text.empty() && ec == std::errc{} && end == text.data() + text.size();
}

// =============================================================================================
// [SECTION] Materials
// =============================================================================================

// A material library an OBJ names, read as load_obj() reads the OBJ: through InputFile, so a
// FIFO, device or folder is refused at once and a file over kMaxMtlFileBytes is refused before
// it is read. A relative name is looked up in the OBJ file's folder. Its text is parsed by
// whoever uses the materials (presets/obj_materials.hpp).
Result<MaterialLibrary> read_material_library(const fs::path& folder, const std::string& name, std::size_t line) {
    const fs::path named{name};
    const fs::path path = named.is_absolute() ? named : folder / named;
    Result<std::string> file = read_regular_file(path, kMaxMtlFileBytes, "MTL files");
    if (!file) return file.error();
    return MaterialLibrary{name, path, line, std::move(file).value()};
}

// More material libraries than this in one OBJ are not read (each may be kMaxMtlFileBytes).
constexpr std::size_t kMaxMtlFiles = 16;

// The file names of an mtllib statement: separated by spaces, a space kept where a '\' escapes it
// (as tinyobjloader reads them).
std::vector<std::string> mtllib_names(std::string_view rest) {
    std::vector<std::string> names;
    std::string name;
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const char c = rest[i];
        if (c == '\\' && i + 1 < rest.size() && rest[i + 1] == ' ') {
            name += ' ';
            ++i;
        } else if (is_space(c)) {
            if (!name.empty()) names.push_back(std::move(name));
            name.clear();
        } else {
            name += c;
        }
    }
    if (!name.empty()) names.push_back(std::move(name));
    return names;
}

// =============================================================================================
// [SECTION] Parsing
// =============================================================================================

struct Corner {
    int position = 0;
    int normal = -1;    // -1: none given
    int texcoord = -1;  // -1: none given
};

struct Face {
    std::uint32_t first = 0;  // its corners: corners[first, next face's first)
    std::uint32_t line = 0;
    std::uint32_t material = 0;  // into ParsedObj::materials
};

// What the parse keeps: elements, and the faces' corners as 0-based indices (negative ones
// resolved; positive ones may still be past the end: ObjParser::finish checks them).
struct ParsedObj {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec3> normals;
    std::vector<Corner> corners;
    std::vector<Face> faces;
    // The usemtl names in the order they first appear; [0] is "", the faces before any usemtl.
    std::vector<std::string> materials{std::string()};
    bool any_usemtl = false;
    std::size_t triangle_count = 0;  // of all faces, also those not kept (over the limit)
    bool over_limit = false;         // more than max_triangles: corners no longer kept
};

// An index that named an element not read yet when its line was parsed (legal: OBJ only asks
// for the element to exist). Kept when it is larger than all kept before, which is enough to
// find the first line naming one past the end once the counts are known.
struct ForwardIndex {
    std::uint32_t line = 0;
    int index = 0;  // as written, 1-based
};

struct ElementKind {
    const char* name;  // "position", "texture coordinate", "normal"
    std::vector<ForwardIndex> forward;
};

std::string plural(std::size_t count, const std::string& noun) {
    return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

std::string out_of_range(const ElementKind& kind, std::string_view written, std::size_t count) {
    return std::string{kind.name} + " index " + printable_field(written, kQuoted) +
           " out of range (the file has " + plural(count, kind.name) + ")";
}

class ObjParser {
public:
    ObjParser(const fs::path& path, std::size_t max_triangles)
        : path_(path), max_triangles_(max_triangles) {}

    // One line; false with error() set when it is not valid OBJ.
    bool line(std::string_view text, std::size_t number) {
        line_ = number;
        if (number == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a BOM
        Words words{text};
        std::string_view keyword;
        if (!words.next(keyword)) return true;
        if (keyword == "v") return vertex(words);
        if (keyword == "vt") return texcoord(words);
        if (keyword == "vn") return normal(words);
        if (keyword == "f") return face(words);
        if (keyword == "mtllib") {
            mtllib(words.rest());
            return true;
        }
        if (keyword == "usemtl") {
            use_material(words.rest());
            return true;
        }
        if (keyword == "o" || keyword == "g" || keyword == "s" || keyword == "l" || keyword == "p") {
            return true;  // names, groups, smoothing, lines and points: not drawn
        }
        if (ignored_++ == 0) {
            first_ignored_line_ = number;
            first_ignored_ = quoted(keyword);
        }
        return true;
    }

    // After the last line: an index past the end of its elements, as an error; warnings.
    bool finish() {
        // The first line (and, on it, position before texture coordinate before normal) that
        // names an element past the end.
        std::optional<std::pair<std::uint32_t, std::string>> first;
        const std::array<std::size_t, 3> counts{parsed_.positions.size(), parsed_.texcoords.size(),
                                                parsed_.normals.size()};
        for (std::size_t k = 0; k < kinds_.size(); ++k) {
            for (const ForwardIndex& f : kinds_[k].forward) {
                if (std::size_t(f.index) <= counts[k]) continue;
                if (!first || f.line < first->first) {
                    first = {f.line, out_of_range(kinds_[k], std::to_string(f.index), counts[k])};
                }
                break;
            }
        }
        if (first) {
            error_ = first->second;
            error_line_ = first->first;
            return false;
        }
        if (ignored_ > 0) {
            warn(first_ignored_line_, "ignored " + plural(ignored_, "line") +
                                          " phonglab does not read, the first " + first_ignored_);
        }
        if (short_faces_ > 0) {
            warn(first_short_face_,
                 "ignored " + plural(short_faces_, "face") + " of fewer than 3 corners");
        }
        return true;
    }

    ParsedObj& parsed() { return parsed_; }
    const std::string& error() const { return error_; }
    std::size_t error_line() const { return error_line_; }
    std::vector<MaterialLibrary>& libraries() { return libraries_; }
    std::vector<std::string>& warnings() { return warnings_; }

private:
    bool fail(std::string what) {
        error_ = std::move(what);
        error_line_ = line_;
        return false;
    }
    void warn(std::size_t line, const std::string& what) {
        warnings_.push_back(path_.string() + ":" + std::to_string(line) + ": " + what);
    }

    bool vertex(Words& words) {
        std::array<float, 3> xyz{};
        std::size_t count = 0;
        std::string why;
        if (!parse_floats(words, xyz.data(), xyz.size(), count, why)) return fail("v: " + why);
        if (count != 3 && count != 4 && count != 6) {
            return fail("v: expected 3 numbers (x y z; or x y z w, or x y z r g b), got " +
                        std::to_string(count));
        }
        parsed_.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
        return true;
    }

    bool texcoord(Words& words) {
        std::array<float, 2> uv{};
        std::size_t count = 0;
        std::string why;
        if (!parse_floats(words, uv.data(), uv.size(), count, why)) return fail("vt: " + why);
        if (count < 1 || count > 3) {
            return fail("vt: expected 1 to 3 numbers (u [v [w]]), got " + std::to_string(count));
        }
        parsed_.texcoords.emplace_back(uv[0], uv[1]);
        return true;
    }

    bool normal(Words& words) {
        std::array<float, 3> xyz{};
        std::size_t count = 0;
        std::string why;
        if (!parse_floats(words, xyz.data(), xyz.size(), count, why)) return fail("vn: " + why);
        if (count != 3) return fail("vn: expected 3 numbers (x y z), got " + std::to_string(count));
        parsed_.normals.emplace_back(xyz[0], xyz[1], xyz[2]);
        return true;
    }

    // One index of a corner, 0-based into `count` elements read so far (`kind` keeps it when it
    // names one not read yet); false (with the error set) when it is not an index or names an
    // element before the first.
    bool resolve(std::string_view text, std::size_t kind, std::size_t count, int& out) {
        int index = 0;
        if (!parse_index(text, index)) {
            return fail("malformed `f' line: " + quoted(text) + " is not an index");
        }
        if (index == 0) {
            return fail("malformed `f' line: index 0 in " + quoted(text) +
                        " (indices count from 1, or back from -1 for the last)");
        }
        if (index < 0) {
            const long long resolved = static_cast<long long>(count) + index;
            if (resolved < 0) return fail(out_of_range(kinds_[kind], text, count));
            out = static_cast<int>(resolved);
            return true;
        }
        if (std::size_t(index) > count) {
            std::vector<ForwardIndex>& forward = kinds_[kind].forward;
            if (forward.empty() || index > forward.back().index) {
                forward.push_back({static_cast<std::uint32_t>(line_), index});
            }
        }
        out = index - 1;
        return true;
    }

    // A corner: v, v/vt, v//vn or v/vt/vn (and v/ or v/vt/, with nothing after the slash).
    bool corner(std::string_view word, Corner& c) {
        constexpr auto npos = std::string_view::npos;
        const std::size_t slash1 = word.find('/');
        const std::size_t slash2 = slash1 == npos ? npos : word.find('/', slash1 + 1);
        if (slash1 == 0 || (slash2 != npos && word.find('/', slash2 + 1) != npos)) {
            return fail("malformed `f' line: " + quoted(word) +
                        " is not a corner (v, v/vt, v//vn or v/vt/vn)");
        }
        if (!resolve(word.substr(0, slash1), 0, parsed_.positions.size(), c.position)) return false;
        if (slash1 != npos) {
            const std::size_t texcoord_end = slash2 == npos ? word.size() : slash2;
            const std::string_view texcoord = word.substr(slash1 + 1, texcoord_end - slash1 - 1);
            if (!texcoord.empty() && !resolve(texcoord, 1, parsed_.texcoords.size(), c.texcoord)) {
                return false;
            }
        }
        if (slash2 != npos && slash2 + 1 < word.size()) {
            return resolve(word.substr(slash2 + 1), 2, parsed_.normals.size(), c.normal);
        }
        return true;
    }

    bool face(Words& words) {
        const std::size_t first = parsed_.corners.size();
        std::size_t corners = 0;
        std::string_view word;
        while (words.next(word)) {
            Corner c;
            if (!corner(word, c)) return false;
            if (!parsed_.over_limit) parsed_.corners.push_back(c);
            ++corners;
        }
        if (corners < 3) {
            if (short_faces_++ == 0) first_short_face_ = line_;
            if (!parsed_.over_limit) parsed_.corners.resize(first);
            return true;
        }
        parsed_.triangle_count += corners - 2;
        if (parsed_.over_limit) return true;
        if (parsed_.triangle_count > max_triangles_) {
            // Too many: the load fails once the whole file is checked; keep nothing more.
            parsed_.over_limit = true;
            parsed_.corners = {};
            parsed_.faces = {};
            return true;
        }
        parsed_.faces.push_back({std::uint32_t(first), std::uint32_t(line_), material_});
        return true;
    }

    // usemtl NAME (the rest of the line, trimmed; a name that is not UTF-8 is read as
    // Windows-1252, as the MTL reader reads newmtl names, so that the two still match).
    void use_material(std::string_view rest) {
        while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
        while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
        const std::string name = is_valid_utf8(rest) ? std::string(rest) : windows1252_to_utf8(rest);
        parsed_.any_usemtl = true;
        const auto [it, inserted] = material_index_.try_emplace(name, std::uint32_t(parsed_.materials.size()));
        if (inserted) parsed_.materials.push_back(name);
        material_ = it->second;
    }

    // Each library is read (its text kept for the caller); one that cannot be read is a warning.
    void mtllib(std::string_view rest) {
        for (const std::string& name : mtllib_names(rest)) {
            if (mtl_names_.count(name) > 0) continue;
            const std::string label = "mtllib " + printable_field(name, kQuoted) + ": ";
            if (mtl_names_.size() == kMaxMtlFiles) {
                if (!mtl_files_capped_) {
                    warn(line_, label + "more than " + std::to_string(kMaxMtlFiles) +
                                    " material libraries; this and later ones ignored");
                }
                mtl_files_capped_ = true;
                return;
            }
            mtl_names_.insert(name);
            Result<MaterialLibrary> library = read_material_library(path_.parent_path(), name, line_);
            if (!library) {
                warn(line_, label + library.error().message + "; materials ignored");
                continue;
            }
            libraries_.push_back(std::move(library).value());
        }
    }

    const fs::path& path_;
    std::size_t max_triangles_;
    ParsedObj parsed_;
    std::array<ElementKind, 3> kinds_{
        {{"position", {}}, {"texture coordinate", {}}, {"normal", {}}}};
    std::size_t line_ = 0;
    std::string error_;
    std::size_t error_line_ = 0;
    std::vector<std::string> warnings_;
    std::size_t ignored_ = 0, first_ignored_line_ = 0;
    std::string first_ignored_;
    std::size_t short_faces_ = 0, first_short_face_ = 0;
    std::set<std::string> mtl_names_;  // the libraries read (or tried), at most kMaxMtlFiles
    bool mtl_files_capped_ = false;
    std::vector<MaterialLibrary> libraries_;
    std::map<std::string, std::uint32_t> material_index_{{std::string(), 0u}};  // usemtl name -> ParsedObj::materials
    std::uint32_t material_ = 0;  // the current usemtl's
};

// =============================================================================================
// [SECTION] Triangulation
// =============================================================================================

using Triple = std::array<std::uint32_t, 3>;  // corners of one polygon, 0-based

// tinyobjloader's split of a quad (kept so that quads load exactly as they did): along the
// shorter diagonal, measured in float; [0 1 2][0 2 3] or [0 1 3][1 2 3].
void split_quad(const std::array<glm::vec3, 4>& p, std::vector<Triple>& out) {
    const glm::vec3 e02 = p[2] - p[0];
    const glm::vec3 e13 = p[3] - p[1];
    const float sqr02 = e02.x * e02.x + e02.y * e02.y + e02.z * e02.z;
    const float sqr13 = e13.x * e13.x + e13.y * e13.y + e13.z * e13.z;
    if (sqr02 < sqr13) {
        out.push_back({0, 1, 2});
        out.push_back({0, 2, 3});
    } else {
        out.push_back({0, 1, 3});
        out.push_back({1, 2, 3});
    }
}

struct Point2 {
    double x = 0.0, y = 0.0;
};

// Twice the signed area of (a, b, c): positive when they turn counter-clockwise.
double orient(const Point2& a, const Point2& b, const Point2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether the polygon (counter-clockwise) is convex, allowing corners that turn the wrong way
// by no more than float rounding could make them: every corner within `tolerance` of turning
// left (none turning back), and the edge directions going round exactly once. O(N).
bool nearly_convex(std::span<const Point2> p, double tolerance) {
    const std::size_t n = p.size();
    // The edges that have a length, in order.
    std::size_t first = 0;
    const auto same = [](const Point2& s, const Point2& t) { return s.x == t.x && s.y == t.y; };
    while (first < n && same(p[first], p[(first + 1) % n])) ++first;
    if (first == n) return false;
    int winding = 0;
    std::size_t i = first;
    Point2 e{p[(i + 1) % n].x - p[i].x, p[(i + 1) % n].y - p[i].y};
    std::size_t steps = 0;
    do {
        // The next edge with a length after edge i.
        std::size_t j = (i + 1) % n;
        Point2 f{p[(j + 1) % n].x - p[j].x, p[(j + 1) % n].y - p[j].y};
        while (f.x == 0.0 && f.y == 0.0) {
            j = (j + 1) % n;
            f = Point2{p[(j + 1) % n].x - p[j].x, p[(j + 1) % n].y - p[j].y};
        }
        const double cross = e.x * f.y - e.y * f.x;
        const double dot = e.x * f.x + e.y * f.y;
        if (cross < 0.0 || dot < 0.0) {
            // The corner's distance from the chord from before it to after it, times the chord.
            const double chord = std::hypot(e.x + f.x, e.y + f.y);
            if (cross < -tolerance * chord) return false;               // turns right
            if (dot < 0.0 && cross <= tolerance * chord) return false;  // turns back
        }
        // Winding of the edge directions around the origin (Sunday's crossing rule).
        if (e.y <= 0.0) {
            if (f.y > 0.0 && cross > 0.0) ++winding;
        } else if (f.y <= 0.0 && cross < 0.0) {
            --winding;
        }
        e = f;
        i = j;
    } while (i != first && ++steps <= n);
    return winding == 1;
}

// Ear clipping of a counter-clockwise polygon. Only reflex corners can lie inside an ear, so an
// ear test asks a k-d tree over them (leaves of a few corners, each node its bounding box) and
// visits only the nodes the ear's triangle touches: a few for a small ear, and few for a long
// thin one too (a uniform grid would visit every cell along it, and some polygons, a comb with
// a straight back, can only be cut into fans of such ears). Corners that stop being reflex are
// skipped, and the tree is rebuilt when half of those in it are gone.
//
// The corners to try wait in a queue, taken in rounds: the first round is every corner in
// order; cutting an ear queues its two neighbours (whose angles just shrank) for the next
// round, and a neighbour of an ear cut in this round waits for the next one too. So one round
// cuts every other corner of a convex run, as earcut does, and ears stay compact instead of
// fanning out from one corner into long slivers; and a spiral, whose only ears are where the
// last ones were cut, stays linear. When the queue runs dry the remaining corners are queued
// again; when such a round cuts nothing, a relaxed one lets corners on an edge or a corner of
// the ear, and ears of no area, pass; when that cuts nothing either (the polygon crosses or
// folds onto itself), or the work grows past a bound, the rest becomes a fan: false.
class EarClipper {
public:
    explicit EarClipper(std::span<const Point2> points) : p_(points), n_(points.size()) {}

    bool run(std::vector<Triple>& out) {
        link_corners();
        build_tree();
        // Bound on the work (ear tests and tree nodes and corners looked at): far above what
        // simple polygons need (tens per corner), low enough that a tangle of 100,000 corners
        // ends in about a second.
        const double log_n = std::log2(double(n_) + 2.0);
        const std::uint64_t budget = std::uint64_t(64.0 * double(n_) * log_n) + 100'000;
        removed_.assign(n_, 0);
        queued_.assign(n_, 0);
        touched_.assign(n_, 0);
        remaining_ = n_;
        while (remaining_ > 3) {
            if (work_ > budget) return fan_rest(alive_, out);
            if (left_in_round_ == 0 && !start_round()) return fan_rest(alive_, out);
            const std::uint32_t v = queue_.front();
            queue_.pop_front();
            --left_in_round_;
            queued_[v] = 0;
            if (removed_[v]) continue;
            if (touched_[v] == round_) {
                enqueue(v);  // a neighbour was cut in this round: next round
                continue;
            }
            ++work_;
            if (is_ear(v, relaxed_)) cut_ear(v, out);
        }
        out.push_back({prev_[alive_], alive_, next_[alive_]});
        return true;
    }

private:
    // The polygon as a ring of corners, and which of them are reflex.
    void link_corners() {
        next_.resize(n_);
        prev_.resize(n_);
        reflex_.assign(n_, 0);
        for (std::uint32_t i = 0; i < n_; ++i) {
            next_[i] = (i + 1) % std::uint32_t(n_);
            prev_[i] = (i + std::uint32_t(n_) - 1) % std::uint32_t(n_);
        }
        for (std::uint32_t i = 0; i < n_; ++i) {
            if (orient(p_[prev_[i]], p_[i], p_[next_[i]]) <= 0.0) {
                reflex_[i] = 1;
                ++reflex_alive_;
            }
        }
    }

    void enqueue(std::uint32_t v) {
        if (!queued_[v]) {
            queued_[v] = 1;
            queue_.push_back(v);
        }
    }

    // The next round: what is queued, or, when nothing is, every corner again (relaxed after a
    // round that cut nothing). False when a relaxed round cut nothing either: give up.
    bool start_round() {
        if (queue_.empty()) {
            if (round_ > 1 && cut_since_refill_ == 0) {
                if (relaxed_) return false;
                relaxed_ = true;
            }
            cut_since_refill_ = 0;
            std::uint32_t v = alive_;
            do {
                enqueue(v);
                v = next_[v];
            } while (v != alive_);
        }
        ++round_;
        left_in_round_ = queue_.size();
        return true;
    }

    // Cuts the ear at `v`: its triangle out, its neighbours joined and queued for the next round.
    void cut_ear(std::uint32_t v, std::vector<Triple>& out) {
        const std::uint32_t a = prev_[v];
        const std::uint32_t c = next_[v];
        out.push_back({a, v, c});
        next_[a] = c;
        prev_[c] = a;
        removed_[v] = 1;
        if (reflex_[v]) {
            reflex_[v] = 0;
            --reflex_alive_;
        }
        update(a);
        update(c);
        --remaining_;
        ++cut_since_refill_;
        relaxed_ = false;
        alive_ = c;
        touched_[a] = touched_[c] = round_;
        enqueue(a);
        enqueue(c);
        if (reflex_alive_ * 2 < reflex_in_tree_ && reflex_in_tree_ > 64) build_tree();
    }

    struct Node {
        Point2 lo, hi;                   // bounding box of its corners
        std::uint32_t begin = 0, end = 0;  // its corners: items_[begin, end)
        std::uint32_t left = 0;          // children left and left + 1... or 0: a leaf
        std::uint32_t right = 0;
    };
    static constexpr std::uint32_t kLeaf = 8;

    // A corner that was reflex and now turns left leaves the tree (lazily: it is skipped).
    void update(std::uint32_t i) {
        if (reflex_[i] && orient(p_[prev_[i]], p_[i], p_[next_[i]]) > 0.0) {
            reflex_[i] = 0;
            --reflex_alive_;
        }
    }

    void build_tree() {
        items_.clear();
        nodes_.clear();
        reflex_in_tree_ = reflex_alive_;
        if (reflex_alive_ == 0) return;
        for (std::uint32_t i = 0; i < n_; ++i) {
            if (reflex_[i]) items_.push_back(i);
        }
        nodes_.reserve(2 * (items_.size() / kLeaf + 1));
        build(0, std::uint32_t(items_.size()));
    }

    std::uint32_t build(std::uint32_t begin, std::uint32_t end) {
        const auto index = std::uint32_t(nodes_.size());
        nodes_.emplace_back();
        Point2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
        Point2 hi{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
        for (std::uint32_t k = begin; k < end; ++k) {
            const Point2& q = p_[items_[k]];
            lo = Point2{std::min(lo.x, q.x), std::min(lo.y, q.y)};
            hi = Point2{std::max(hi.x, q.x), std::max(hi.y, q.y)};
        }
        std::uint32_t left = 0, right = 0;
        if (end - begin > kLeaf) {
            // Split at the median along the box's longer side.
            const bool by_x = hi.x - lo.x >= hi.y - lo.y;
            const std::uint32_t middle = begin + (end - begin) / 2;
            std::nth_element(items_.begin() + begin, items_.begin() + middle, items_.begin() + end,
                             [this, by_x](std::uint32_t s, std::uint32_t t) {
                                 return by_x ? p_[s].x < p_[t].x : p_[s].y < p_[t].y;
                             });
            left = build(begin, middle);
            right = build(middle, end);
        }
        nodes_[index] = Node{lo, hi, begin, end, left, right};
        return index;
    }

    // Whether the (closed) box may meet the triangle a, b, c (counter-clockwise): not wholly to
    // one side of its bounding box or of one of its edges.
    static bool touches(const Node& node, const Point2& a, const Point2& b, const Point2& c) {
        if (node.hi.x < std::min({a.x, b.x, c.x}) || node.lo.x > std::max({a.x, b.x, c.x}) ||
            node.hi.y < std::min({a.y, b.y, c.y}) || node.lo.y > std::max({a.y, b.y, c.y})) {
            return false;
        }
        const std::array<Point2, 4> box{node.lo, Point2{node.hi.x, node.lo.y}, node.hi,
                                        Point2{node.lo.x, node.hi.y}};
        for (const auto& edge : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
            const auto outside = [&edge](const Point2& q) { return orient(edge.first, edge.second, q) < 0.0; };
            if (std::all_of(box.begin(), box.end(), outside)) return false;
        }
        return true;
    }

    bool is_ear(std::uint32_t v, bool relaxed) {
        const std::uint32_t a = prev_[v];
        const std::uint32_t c = next_[v];
        const Point2& pa = p_[a];
        const Point2& pv = p_[v];
        const Point2& pc = p_[c];
        const double turn = orient(pa, pv, pc);
        if (relaxed ? turn < 0.0 : turn <= 0.0) return false;
        if (reflex_alive_ == 0) return true;
        const auto same = [](const Point2& s, const Point2& t) { return s.x == t.x && s.y == t.y; };
        std::array<std::uint32_t, 64> stack{};
        std::size_t depth = 0;
        stack[depth++] = 0;
        while (depth > 0) {
            const Node& node = nodes_[stack[--depth]];
            ++work_;
            if (!touches(node, pa, pv, pc)) continue;
            if (node.left != 0) {
                stack[depth++] = node.left;
                stack[depth++] = node.right;
                continue;
            }
            for (std::uint32_t k = node.begin; k < node.end; ++k) {
                const std::uint32_t q = items_[k];
                ++work_;
                if (!reflex_[q] || q == a || q == v || q == c) continue;
                const Point2& pq = p_[q];
                if (same(pq, pa) || same(pq, pv) || same(pq, pc)) continue;
                const double s0 = orient(pa, pv, pq);
                const double s1 = orient(pv, pc, pq);
                const double s2 = orient(pc, pa, pq);
                const bool inside = relaxed ? (s0 > 0.0 && s1 > 0.0 && s2 > 0.0)
                                            : (s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0);
                if (inside) return false;
            }
        }
        return true;
    }

    bool fan_rest(std::uint32_t v, std::vector<Triple>& out) const {
        for (std::uint32_t u = next_[v]; next_[u] != v; u = next_[u]) {
            out.push_back({v, u, next_[u]});
        }
        return false;
    }

    std::span<const Point2> p_;
    std::size_t n_;
    std::vector<std::uint32_t> next_, prev_;
    std::vector<std::uint8_t> reflex_;  // reflex (or straight) and still in the polygon
    std::size_t reflex_alive_ = 0, reflex_in_tree_ = 0;
    std::uint64_t work_ = 0;
    std::vector<std::uint32_t> items_;  // the reflex corners when the tree was built
    std::vector<Node> nodes_;           // nodes_[0]: the root
    // The rounds: the corners to try, in order; per corner whether it is cut, whether it is
    // queued, and the round in which a neighbour of it was last cut.
    std::vector<std::uint8_t> removed_, queued_;
    std::vector<std::uint32_t> touched_;
    std::deque<std::uint32_t> queue_;
    std::size_t remaining_ = 0;       // corners still in the polygon
    std::uint32_t alive_ = 0;         // one of them
    std::uint32_t round_ = 1;
    std::size_t left_in_round_ = 0;   // queued corners of this round still to try
    std::size_t cut_since_refill_ = 0;
    bool relaxed_ = false;            // corners on an edge, and ears of no area, pass
};

// The triangles of one face of `corners` (positions p), as corner numbers wound as the face is:
// a triangle as it is, a quad along its shorter diagonal, a larger polygon by a fan when it is
// (nearly) convex in its plane and by ear clipping when not. False when the polygon could not be
// triangulated properly (it crosses itself or folds onto itself) and became a fan.
bool triangulate(std::span<const glm::vec3> p, std::vector<Triple>& out) {
    const std::size_t n = p.size();
    if (n == 3) {
        out.push_back({0, 1, 2});
        return true;
    }
    if (n == 4) {
        split_quad({p[0], p[1], p[2], p[3]}, out);
        return true;
    }
    const auto fan = [&] {
        for (std::uint32_t k = 1; k + 1 < n; ++k) out.push_back({0, k, k + 1});
    };
    // The polygon's plane: Newell's normal (twice the area projected on each axis).
    const glm::dvec3 origin{p[0]};
    glm::dvec3 normal{0.0};
    for (std::size_t k = 1; k + 1 < n; ++k) {
        normal += glm::cross(glm::dvec3{p[k]} - origin, glm::dvec3{p[k + 1]} - origin);
    }
    const glm::dvec3 size = glm::abs(normal);
    if (!(size.x + size.y + size.z > 0.0) || !std::isfinite(size.x + size.y + size.z)) {
        fan();  // no area: its triangles have none either (and are dropped)
        return true;
    }
    // Projected on the axis plane the normal is most along, turned counter-clockwise: the
    // coordinates stay the file's floats.
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const double flip = normal[axis] < 0.0 ? -1.0 : 1.0;
    std::vector<Point2> points(n);
    double largest = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        points[k] = Point2{flip * double(p[k][u]), double(p[k][w])};
        largest = std::max({largest, std::abs(points[k].x), std::abs(points[k].y)});
    }
    // A corner off by a few float roundings of the largest coordinate still counts as convex.
    if (nearly_convex(points, largest * 0x1p-22)) {
        fan();
        return true;
    }
    return EarClipper{points}.run(out);
}

// =============================================================================================
// [SECTION] load_obj
// =============================================================================================

struct Triangle {
    std::array<Corner, 3> corners;
    glm::dvec3 face{0.0};  // cross(p1 - p0, p2 - p0): twice the area times the unit normal
    std::uint32_t material = 0;  // its face's
};

// A deduplicated vertex: position index, texture coordinate index and the bits of the (unit,
// float) normal.
struct VertexKey {
    int position = 0;
    int texcoord = -1;
    std::uint32_t nx = 0;
    std::uint32_t ny = 0;
    std::uint32_t nz = 0;
    bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
    std::size_t operator()(const VertexKey& key) const noexcept {
        std::uint64_t h = static_cast<std::uint32_t>(key.position);
        for (const std::uint32_t word :
             {static_cast<std::uint32_t>(key.texcoord), key.nx, key.ny, key.nz}) {
            h ^= word + 0x9e3779b97f4a7c15ULL + (h << 6U) + (h >> 2U);
        }
        return static_cast<std::size_t>(h);
    }
};

std::uint32_t float_bits(float value) { return std::bit_cast<std::uint32_t>(value + 0.0f); }

// `n` normalised, or nothing when it is zero or not finite.
std::optional<glm::dvec3> unit(const glm::dvec3& n) {
    const double length = glm::length(n);
    if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
    const glm::dvec3 u = n / length;
    if (!std::isfinite(u.x) || !std::isfinite(u.y) || !std::isfinite(u.z)) return std::nullopt;
    return u;
}

// The triangles of every face (triangulated), with their face normals; per position, the
// area-weighted sum of the face normals around it and whether any triangle uses it; and what
// triangulation met: zero-area triangles dropped, polygons that cross themselves.
struct TriangleSet {
    std::vector<Triangle> triangles;
    std::vector<glm::dvec3> smooth;
    std::vector<bool> used;
    std::size_t zero_area = 0;
    std::size_t tangled = 0, first_tangled = 0, first_tangled_corners = 0;
};

TriangleSet build_triangles(const ParsedObj& obj) {
    const std::vector<glm::vec3>& positions = obj.positions;
    const std::size_t position_count = positions.size();
    const auto position = [&positions](int index) {
        return glm::dvec3{positions[std::size_t(index)]};
    };
    TriangleSet set;
    std::vector<Triangle>& triangles = set.triangles;
    triangles.reserve(obj.triangle_count);
    set.smooth.assign(position_count, glm::dvec3{0.0});
    set.used.assign(position_count, false);
    std::vector<Triple> split;
    std::vector<glm::vec3> polygon;
    for (std::size_t f = 0; f < obj.faces.size(); ++f) {
        const std::size_t first = obj.faces[f].first;
        const std::size_t end =
            f + 1 < obj.faces.size() ? obj.faces[f + 1].first : obj.corners.size();
        const std::span<const Corner> corners{obj.corners.data() + first, end - first};
        polygon.clear();
        for (const Corner& c : corners) polygon.push_back(positions[std::size_t(c.position)]);
        split.clear();
        if (!triangulate(polygon, split) && set.tangled++ == 0) {
            set.first_tangled = obj.faces[f].line;
            set.first_tangled_corners = corners.size();
        }
        for (const Triple& k : split) {
            Triangle t{{corners[k[0]], corners[k[1]], corners[k[2]]}, glm::dvec3{0.0}, obj.faces[f].material};
            const glm::dvec3 p0 = position(t.corners[0].position);
            const glm::dvec3 p1 = position(t.corners[1].position);
            const glm::dvec3 p2 = position(t.corners[2].position);
            t.face = glm::cross(p1 - p0, p2 - p0);
            if (!(glm::length(t.face) > 0.0)) {
                ++set.zero_area;
                continue;
            }
            for (const Corner& c : t.corners) {
                set.smooth[static_cast<std::size_t>(c.position)] += t.face;
                set.used[static_cast<std::size_t>(c.position)] = true;
            }
            triangles.push_back(t);
        }
    }
    return set;
}

// The warning for polygons that cross or fold onto themselves: the first one's corners, and how many.
std::string tangled_warning(std::size_t tangled, std::size_t first_corners) {
    const std::string more = tangled > 1 ? " (" + std::to_string(tangled) + " such polygons)" : std::string{};
    return "a polygon of " + std::to_string(first_corners) +
           " corners crosses or folds onto itself: drawn as a fan, which may cover the wrong area" + more;
}

// The centre of the bounding box of the used positions and the scale that brings the farthest
// of them to distance 1; nothing when the model has no extent.
std::optional<std::pair<glm::dvec3, double>> unit_sphere_placement(const std::vector<glm::vec3>& positions,
                                                                   const std::vector<bool>& used) {
    glm::dvec3 lo{std::numeric_limits<double>::max()};
    glm::dvec3 hi{std::numeric_limits<double>::lowest()};
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!used[i]) continue;
        lo = glm::min(lo, glm::dvec3{positions[i]});
        hi = glm::max(hi, glm::dvec3{positions[i]});
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius = 0.0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (used[i]) radius = std::max(radius, glm::length(glm::dvec3{positions[i]} - centre));
    }
    if (!(radius > 0.0) || !std::isfinite(radius)) return std::nullopt;
    return std::pair{centre, 1.0 / radius};
}

// One load of a file: its steps, each failing with a message that names the file (and the line,
// where there is one); the warnings they give, in order.
class ObjLoad {
public:
    ObjLoad(const fs::path& path, const ObjProgress& progress)
        : path_(path), name_(path.string()), progress_(progress) {}

    Result<Mesh> mesh(bool normalize_to_unit_sphere, std::size_t max_triangles) {
        Result<ParsedObj> parsed = parse(max_triangles);
        if (!parsed.ok()) return parsed.error();
        ParsedObj& obj = parsed.value();
        const Result<TriangleSet> set = triangles(obj);
        if (!set.ok()) return set.error();
        // Placement: centre of the bounding box of the used positions, radius 1.
        glm::dvec3 centre{0.0};
        double scale = 1.0;
        if (normalize_to_unit_sphere) {
            const auto placement = unit_sphere_placement(obj.positions, set->used);
            if (!placement) {
                return error("cannot scale to the unit sphere: the model has no extent");
            }
            std::tie(centre, scale) = *placement;
        }
        if (cancelled(kTriangulated)) return error("cancelled");
        Result<Mesh> mesh = vertices(obj, *set, centre, scale);
        if (mesh.ok() && cancelled(1.0)) return error("cancelled");
        return mesh;
    }

    std::vector<std::string>& warnings() { return warnings_; }
    std::vector<MaterialLibrary>& libraries() { return libraries_; }

private:
    Error error(const std::string& what, std::optional<std::size_t> line = {}) const {
        return Error{located(line, what)};
    }
    std::string located(std::optional<std::size_t> line, const std::string& what) const {
        return line ? name_ + ":" + std::to_string(*line) + ": " + what : name_ + ": " + what;
    }
    // Tells `progress` how far the load has got; true when it cancels the load.
    bool cancelled(double fraction) const { return progress_ && !progress_(fraction); }

    // The file parsed, streamed through the one opening path: the first 60% of the progress.
    Result<ParsedObj> parse(std::size_t max_triangles) {
        InputFile file = InputFile::open(path_, kMaxObjFileBytes, "OBJ files");
        if (!file.is_open()) return error(file.error());
        ObjParser parser{path_, max_triangles};
        ObjReader reader{file, progress_};
        std::string_view text;
        std::size_t number = 0;
        while (reader.next(text)) {
            if (!parser.line(text, ++number)) return error(parser.error(), parser.error_line());
        }
        if (reader.cancelled()) return error("cancelled");
        if (!reader.error().empty()) return error(reader.error());
        if (!parser.finish()) return error(parser.error(), parser.error_line());
        warnings_ = std::move(parser.warnings());
        libraries_ = std::move(parser.libraries());
        ParsedObj& obj = parser.parsed();
        if (obj.triangle_count == 0) return error("no faces");
        if (cancelled(kParsed)) return error("cancelled");
        if (obj.over_limit) {
            return error("too many triangles: " + std::to_string(obj.triangle_count) +
                         " (at most " + std::to_string(max_triangles) + ")");
        }
        return std::move(obj);
    }

    // Triangles, face normals, and the area-weighted sums of face normals per position index;
    // the faces' corners are let go once they are triangles.
    Result<TriangleSet> triangles(ParsedObj& obj) {
        TriangleSet set = build_triangles(obj);
        obj.corners = {};
        obj.faces = {};
        if (set.tangled > 0) {
            warnings_.push_back(located(set.first_tangled,
                                        tangled_warning(set.tangled, set.first_tangled_corners)));
        }
        const std::size_t zero_area = set.zero_area;
        if (set.triangles.empty()) {
            return error(zero_area == 1 ? std::string{"no faces (the only triangle has zero area)"}
                                        : "no faces (all " + std::to_string(zero_area) +
                                              " triangles have zero area)");
        }
        if (zero_area > 0) {
            const std::string plural = zero_area == 1 ? "" : "s";
            warnings_.push_back(located(std::nullopt, "dropped " + std::to_string(zero_area) +
                                                          " zero-area triangle" + plural));
        }
        return set;
    }

    // Vertices, one per distinct (position index, texture coordinate index, normal), each
    // position moved by -centre and scaled by `scale`: the last 25% of the progress.
    Result<Mesh> vertices(const ParsedObj& obj, const TriangleSet& set, const glm::dvec3& centre,
                          double scale) {
        const std::vector<Triangle>& triangles = set.triangles;
        const std::size_t report_every = std::max<std::size_t>(triangles.size() / 25, 4096);
        const auto fraction = [&](std::size_t count) {
            return kTriangulated + (1.0 - kTriangulated) * double(count) / double(triangles.size());
        };
        std::size_t done = 0;
        Mesh mesh;
        mesh.indices.reserve(triangles.size() * 3);
        std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> vertex_of;
        vertex_of.reserve(std::min(triangles.size() * 3, obj.positions.size() * 2 + 16));
        const std::vector<std::uint32_t> order = material_order(obj, triangles, mesh.groups);
        for (const std::uint32_t index : order) {
            const Triangle& t = triangles[index];
            if (++done % report_every == 0 && cancelled(fraction(done))) return error("cancelled");
            const glm::dvec3 fallback = unit(t.face).value_or(glm::dvec3{0.0, 0.0, 1.0});
            for (const Corner& c : t.corners) {
                const glm::vec3 nf = corner_normal(obj, set, c, fallback);
                const VertexKey key{c.position, c.texcoord, float_bits(nf.x), float_bits(nf.y),
                                    float_bits(nf.z)};
                const auto [it, inserted] =
                    vertex_of.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
                if (inserted) {
                    const glm::dvec3 at{obj.positions[std::size_t(c.position)]};
                    const glm::dvec3 p = (at - centre) * scale;
                    const glm::vec2 uv =
                        c.texcoord >= 0 ? obj.texcoords[std::size_t(c.texcoord)] : glm::vec2{0.0f};
                    mesh.vertices.push_back(Vertex{
                        glm::vec3{static_cast<float>(p.x), static_cast<float>(p.y),
                                  static_cast<float>(p.z)},
                        nf, uv});
                }
                mesh.indices.push_back(it->second);
            }
        }
        return mesh;
    }

    // The order triangles are written in: the file's, or with usemtl each material's triangles
    // together (in the order the materials first appear, the file's order within each: a
    // counting sort), and the groups that order gives (none without usemtl).
    static std::vector<std::uint32_t> material_order(const ParsedObj& obj, const std::vector<Triangle>& triangles,
                                                     std::vector<MeshGroup>& groups) {
        std::vector<std::uint32_t> order(triangles.size());
        if (!obj.any_usemtl) {
            for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
            return order;
        }
        std::vector<std::size_t> start(obj.materials.size() + 1, 0);
        for (const Triangle& t : triangles) ++start[t.material + 1];
        for (std::size_t m = 0; m < obj.materials.size(); ++m) {
            if (start[m + 1] > 0) {
                groups.push_back(MeshGroup{obj.materials[m], std::uint32_t(start[m] * 3), std::uint32_t(start[m + 1] * 3)});
            }
            start[m + 1] += start[m];
        }
        for (std::size_t i = 0; i < triangles.size(); ++i) order[start[triangles[i].material]++] = std::uint32_t(i);
        return order;
    }

    // A corner's normal: the file's, or the smooth one of its position; `fallback` (its
    // triangle's) when that is zero or not finite.
    static glm::vec3 corner_normal(const ParsedObj& obj, const TriangleSet& set, const Corner& c,
                                   const glm::dvec3& fallback) {
        const std::optional<glm::dvec3> n =
            c.normal >= 0 ? unit(glm::dvec3{obj.normals[static_cast<std::size_t>(c.normal)]})
                          : unit(set.smooth[static_cast<std::size_t>(c.position)]);
        const glm::dvec3 normal = n.value_or(fallback);
        return glm::vec3{static_cast<float>(normal.x), static_cast<float>(normal.y),
                         static_cast<float>(normal.z)};
    }

    const fs::path& path_;
    std::string name_;
    const ObjProgress& progress_;
    std::vector<std::string> warnings_;
    std::vector<MaterialLibrary> libraries_;
};

}  // namespace


ObjLoadResult load_obj(const fs::path& path, bool normalize_to_unit_sphere) {
    return load_obj(path, normalize_to_unit_sphere, kMaxObjTriangles);
}

ObjLoadResult load_obj(const fs::path& path, bool normalize_to_unit_sphere,
                       std::size_t max_triangles, const ObjProgress& progress) {
    ObjLoad load{path, progress};
    Result<Mesh> mesh = load.mesh(normalize_to_unit_sphere, max_triangles);
    return ObjLoadResult{std::move(mesh), std::move(load.warnings()), std::move(load.libraries())};
}

// =============================================================================================
// [SECTION] ObjLoadJob
// =============================================================================================

ObjLoadJob::ObjLoadJob(fs::path path, bool normalize_to_unit_sphere, std::size_t max_triangles)
    : path_(std::move(path)), thread_([this, normalize_to_unit_sphere, max_triangles] {
          result_ = load_obj(path_, normalize_to_unit_sphere, max_triangles, [this](double fraction) {
              progress_.store(fraction, std::memory_order_relaxed);
              return !cancel_.load(std::memory_order_relaxed);
          });
          done_.store(true, std::memory_order_release);
      }) {}

ObjLoadJob::~ObjLoadJob() {
    cancel_.store(true, std::memory_order_relaxed);
    thread_.join();
}

std::optional<ObjLoadResult> ObjLoadJob::poll() {
    if (taken_ || !done_.load(std::memory_order_acquire)) return std::nullopt;
    taken_ = true;
    return std::move(result_);
}

}  // namespace phonglab
