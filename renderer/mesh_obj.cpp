#include "renderer/mesh_obj.hpp"

#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace phonglab {

namespace {

namespace fs = std::filesystem;

// The shares of a load its progress reports give: parsing the file (by bytes read) up to
// kParsed, the triangles up to kTriangulated, the vertices (normals, welding) up to 1.
constexpr double kParsed = 0.6, kTriangulated = 0.75;

// The file as tinyobjloader reads it, telling `progress` how far it has got (the first 60% of
// a load), about every 1%. When `progress` says stop, it gives end-of-file: the parse ends.
class ProgressBuffer : public std::streambuf {
public:
    ProgressBuffer(std::streambuf& file, std::uintmax_t size, const ObjProgress& progress)
        : file_(file), size_(size), progress_(progress), step_(std::max<std::uintmax_t>(size / 100, 1 << 16)) {}
    bool cancelled() const { return cancelled_; }

protected:
    int_type underflow() override {
        if (cancelled_) return traits_type::eof();
        const std::streamsize got = file_.sgetn(chunk_.data(), std::streamsize(chunk_.size()));
        if (got <= 0) return traits_type::eof();
        read_ += std::uintmax_t(got);
        if (progress_ && size_ > 0 && read_ >= next_report_) {
            next_report_ = read_ + step_;
            if (!progress_(kParsed * double(std::min(read_, size_)) / double(size_))) {
                cancelled_ = true;
                return traits_type::eof();
            }
        }
        setg(chunk_.data(), chunk_.data(), chunk_.data() + got);
        return traits_type::to_int_type(chunk_[0]);
    }

private:
    std::streambuf& file_;
    std::uintmax_t size_;
    const ObjProgress& progress_;
    std::uintmax_t step_, read_ = 0, next_report_ = 0;
    std::array<char, 1 << 16> chunk_{};
    bool cancelled_ = false;
};

std::string_view trim(std::string_view text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

std::vector<std::string> nonempty_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = trim(std::string_view{text}.substr(start, end - start));
        if (!line.empty()) lines.emplace_back(line);
        start = end + 1;
    }
    return lines;
}

// The line number in one of tinyobjloader's messages ("... line 12.)", "line: 12"), if any.
std::optional<std::size_t> line_in_message(std::string_view message) {
    for (std::size_t at = message.find("line"); at != std::string_view::npos;
         at = message.find("line", at + 4)) {
        std::size_t pos = at + 4;
        if (pos < message.size() && message[pos] == ':') ++pos;
        while (pos < message.size() && (message[pos] == ' ' || message[pos] == '\t')) ++pos;
        std::size_t line = 0;
        const auto [end, ec] =
            std::from_chars(message.data() + pos, message.data() + message.size(), line);
        if (ec == std::errc{} && end != message.data() + pos && line > 0) return line;
    }
    return std::nullopt;
}

// tinyobjloader's parse failures, reworded: "Failed parse `f' line(e.g. zero value for face
// index. line 3.)" becomes "malformed `f' line (an index is zero or not a number)".
std::string reword_parse_error(const std::string& message) {
    constexpr std::string_view prefix = "Failed parse `";
    if (message.rfind(prefix, 0) == 0) {
        const std::size_t end = message.find('\'', prefix.size());
        if (end != std::string::npos) {
            return "malformed `" + message.substr(prefix.size(), end - prefix.size()) +
                   "' line (an index is zero or not a number)";
        }
    }
    return message;
}

bool parse_int(std::string_view text, long long& value) {
    if (text.empty()) return false;
    if (text.front() == '+') text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc{} && end == text.data() + text.size();
}

bool starts_with_keyword(std::string_view line, std::string_view keyword) {
    return line.size() > keyword.size() && line.substr(0, keyword.size()) == keyword &&
           (line[keyword.size()] == ' ' || line[keyword.size()] == '\t');
}

struct BadIndex {
    std::size_t line = 0;
    std::string what;
};

// Finds the first face corner whose position, texture coordinate or normal index is out of
// range, the way tinyobjloader resolves them (1-based; negative = relative to the elements
// read so far). tinyobjloader only warns about these (and silently drops quads that have
// one), without the line, so the file is scanned again when it reported one.
std::optional<BadIndex> find_bad_index(const fs::path& path, std::size_t position_count,
                                       std::size_t texcoord_count, std::size_t normal_count) {
    std::ifstream in{path};
    std::string text;
    std::size_t number = 0;
    long long positions_seen = 0;
    long long texcoords_seen = 0;
    long long normals_seen = 0;
    while (std::getline(in, text)) {
        ++number;
        const std::string_view line = trim(text);
        if (starts_with_keyword(line, "v")) {
            ++positions_seen;
        } else if (starts_with_keyword(line, "vt")) {
            ++texcoords_seen;
        } else if (starts_with_keyword(line, "vn")) {
            ++normals_seen;
        } else if (starts_with_keyword(line, "f")) {
            std::size_t pos = 1;
            while (pos < line.size()) {
                const std::size_t start = line.find_first_not_of(" \t", pos);
                if (start == std::string_view::npos) break;
                const std::size_t end = std::min(line.find_first_of(" \t", start), line.size());
                const std::string_view corner = line.substr(start, end - start);
                pos = end;

                const std::size_t slash1 = corner.find('/');
                const std::size_t slash2 =
                    slash1 == std::string_view::npos ? slash1 : corner.find('/', slash1 + 1);
                const auto check = [&](std::string_view field, long long seen, std::size_t count,
                                       const char* kind) -> std::optional<BadIndex> {
                    long long index = 0;
                    if (!parse_int(field, index) || index == 0) return std::nullopt;
                    const long long resolved = index > 0 ? index - 1 : seen + index;
                    if (resolved >= 0 && resolved < static_cast<long long>(count)) {
                        return std::nullopt;
                    }
                    return BadIndex{number, std::string{kind} + " index " + std::string{field} +
                                                " out of range (the file has " +
                                                std::to_string(count) + " " + kind +
                                                (count == 1 ? "" : "s") + ")"};
                };
                if (auto bad = check(corner.substr(0, slash1), positions_seen, position_count,
                                     "position")) {
                    return bad;
                }
                if (slash1 != std::string_view::npos) {
                    const std::size_t texcoord_end =
                        slash2 == std::string_view::npos ? corner.size() : slash2;
                    if (auto bad = check(corner.substr(slash1 + 1, texcoord_end - slash1 - 1),
                                         texcoords_seen, texcoord_count, "texture coordinate")) {
                        return bad;
                    }
                }
                if (slash2 != std::string_view::npos) {
                    if (auto bad = check(corner.substr(slash2 + 1), normals_seen, normal_count,
                                         "normal")) {
                        return bad;
                    }
                }
            }
        }
    }
    return std::nullopt;
}

struct Corner {
    int position = 0;
    int normal = -1;    // -1: none given
    int texcoord = -1;  // -1: none given
};

struct Triangle {
    std::array<Corner, 3> corners;
    glm::dvec3 face{0.0};  // cross(p1 - p0, p2 - p0): twice the area times the unit normal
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

}  // namespace

ObjLoadResult load_obj(const fs::path& path, bool normalize_to_unit_sphere) {
    return load_obj(path, normalize_to_unit_sphere, kMaxObjTriangles);
}

ObjLoadResult load_obj(const fs::path& path, bool normalize_to_unit_sphere,
                       std::size_t max_triangles, const ObjProgress& progress) {
    ObjLoadResult result;
    const std::string name = path.string();
    const auto located = [&name](std::optional<std::size_t> line, const std::string& what) {
        return line ? name + ":" + std::to_string(*line) + ": " + what : name + ": " + what;
    };
    const auto fail = [&](const std::string& what, std::optional<std::size_t> line = {}) {
        result.error = located(line, what);
        result.mesh.reset();
        return result;
    };

    // The file itself.
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) return fail("no such file");
    if (ec) return fail("cannot access the file: " + ec.message());
    if (fs::is_directory(status)) return fail("not a regular file (it is a directory)");
    if (!fs::is_regular_file(status)) return fail("not a regular file");
    const std::uintmax_t file_bytes = fs::file_size(path, ec);
    if (!ec && file_bytes > kMaxObjFileBytes) {
        return fail("the file is " + std::to_string(file_bytes) + " bytes (at most " +
                    std::to_string(kMaxObjFileBytes) + ")");
    }
    std::ifstream file{path, std::ios::binary};
    if (!file) {
        const int code = errno;
        return fail("cannot open the file" +
                    (code != 0 ? ": " + std::generic_category().message(code) : std::string{}));
    }
    ProgressBuffer buffer(*file.rdbuf(), ec ? 0 : file_bytes, progress);
    std::istream stream(&buffer);

    // Parse. Materials are looked up next to the file (and ignored).
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn;
    std::string err;
    std::string material_dir = path.parent_path().string();
    if (!material_dir.empty() && material_dir.back() != '/') material_dir += '/';
    tinyobj::MaterialFileReader material_reader{material_dir};
    const bool parsed = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream,
                                         &material_reader, /*triangulate=*/true,
                                         /*default_vcols_fallback=*/false);
    if (buffer.cancelled()) return fail("cancelled");
    if (!parsed) {
        const std::vector<std::string> lines = nonempty_lines(err);
        const std::string message = lines.empty() ? "cannot parse the file" : lines.front();
        return fail(reword_parse_error(message), line_in_message(message));
    }

    bool index_problem = false;
    for (const std::string& line : nonempty_lines(warn)) {
        if (line.find("Vertex indices out of bounds") != std::string::npos ||
            line.find("Vertex normal indices out of bounds") != std::string::npos ||
            line.find("Vertex texcoord indices out of bounds") != std::string::npos ||
            line.find("invalid vertex index") != std::string::npos) {
            index_problem = true;  // reported below, with the line
            continue;
        }
        result.warnings.push_back(located(line_in_message(line), line));
    }
    for (const std::string& line : nonempty_lines(err)) {
        result.warnings.push_back(located(line_in_message(line), line));
    }

    // Check the indices and count the triangles.
    const std::size_t position_count = attrib.vertices.size() / 3;
    const std::size_t normal_count = attrib.normals.size() / 3;
    const std::size_t texcoord_count = attrib.texcoords.size() / 2;
    std::size_t triangle_count = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (const unsigned int corners : shape.mesh.num_face_vertices) {
            if (corners >= 3) triangle_count += corners - 2;
            for (std::size_t k = 0; k < corners && offset + k < shape.mesh.indices.size(); ++k) {
                const tinyobj::index_t& index = shape.mesh.indices[offset + k];
                if (index.vertex_index < 0 ||
                    static_cast<std::size_t>(index.vertex_index) >= position_count ||
                    index.normal_index < -1 ||
                    (index.normal_index >= 0 &&
                     static_cast<std::size_t>(index.normal_index) >= normal_count) ||
                    index.texcoord_index < -1 ||
                    (index.texcoord_index >= 0 &&
                     static_cast<std::size_t>(index.texcoord_index) >= texcoord_count)) {
                    index_problem = true;
                }
            }
            offset += corners;
        }
    }
    if (index_problem) {
        if (const auto bad = find_bad_index(path, position_count, texcoord_count, normal_count)) {
            return fail(bad->what, bad->line);
        }
        return fail("a face index is out of range");
    }
    if (triangle_count == 0) return fail("no faces");
    if (progress && !progress(kParsed)) return fail("cancelled");
    if (triangle_count > max_triangles) {
        return fail("too many triangles: " + std::to_string(triangle_count) + " (at most " +
                    std::to_string(max_triangles) + ")");
    }

    // Triangles (fans of whatever tinyobjloader left as polygons), face normals, and the
    // area-weighted sums of face normals per position index.
    const auto position = [&attrib](int index) {
        const auto i = static_cast<std::size_t>(index) * 3;
        return glm::dvec3{attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]};
    };
    std::vector<Triangle> triangles;
    triangles.reserve(triangle_count);
    std::vector<glm::dvec3> smooth(position_count, glm::dvec3{0.0});
    std::vector<bool> used(position_count, false);
    std::size_t zero_area = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (const unsigned int corners : shape.mesh.num_face_vertices) {
            const auto corner = [&](std::size_t k) {
                const tinyobj::index_t& index = shape.mesh.indices[offset + k];
                return Corner{index.vertex_index, index.normal_index, index.texcoord_index};
            };
            for (std::size_t k = 1; k + 1 < corners; ++k) {
                Triangle t{{corner(0), corner(k), corner(k + 1)}, glm::dvec3{0.0}};
                const glm::dvec3 p0 = position(t.corners[0].position);
                const glm::dvec3 p1 = position(t.corners[1].position);
                const glm::dvec3 p2 = position(t.corners[2].position);
                for (const glm::dvec3& p : {p0, p1, p2}) {
                    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                        return fail("a vertex position is not a finite number");
                    }
                }
                t.face = glm::cross(p1 - p0, p2 - p0);
                if (!(glm::length(t.face) > 0.0)) {
                    ++zero_area;
                    continue;
                }
                for (const Corner& c : t.corners) {
                    smooth[static_cast<std::size_t>(c.position)] += t.face;
                    used[static_cast<std::size_t>(c.position)] = true;
                }
                triangles.push_back(t);
            }
            offset += corners;
        }
    }
    if (triangles.empty()) {
        return fail(zero_area == 1 ? std::string{"no faces (the only triangle has zero area)"}
                                   : "no faces (all " + std::to_string(zero_area) +
                                         " triangles have zero area)");
    }
    if (zero_area > 0) {
        result.warnings.push_back(located(
            std::nullopt, "dropped " + std::to_string(zero_area) + " zero-area triangle" +
                              (zero_area == 1 ? "" : "s")));
    }

    // Placement: centre of the bounding box of the used positions, radius 1.
    glm::dvec3 centre{0.0};
    double scale = 1.0;
    if (normalize_to_unit_sphere) {
        glm::dvec3 lo{std::numeric_limits<double>::max()};
        glm::dvec3 hi{std::numeric_limits<double>::lowest()};
        for (std::size_t i = 0; i < position_count; ++i) {
            if (!used[i]) continue;
            lo = glm::min(lo, position(static_cast<int>(i)));
            hi = glm::max(hi, position(static_cast<int>(i)));
        }
        centre = 0.5 * (lo + hi);
        double radius = 0.0;
        for (std::size_t i = 0; i < position_count; ++i) {
            if (used[i]) radius = std::max(radius, glm::length(position(static_cast<int>(i)) - centre));
        }
        if (!(radius > 0.0) || !std::isfinite(radius)) {
            return fail("cannot scale to the unit sphere: the model has no extent");
        }
        scale = 1.0 / radius;
    }

    if (progress && !progress(kTriangulated)) return fail("cancelled");

    // Vertices, one per distinct (position index, texture coordinate index, normal).
    const std::size_t report_every = std::max<std::size_t>(triangles.size() / 25, 4096);
    std::size_t done = 0;
    Mesh mesh;
    mesh.indices.reserve(triangles.size() * 3);
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> vertex_of;
    vertex_of.reserve(std::min(triangles.size() * 3, position_count * 2 + 16));
    for (const Triangle& t : triangles) {
        if (progress && ++done % report_every == 0 &&
            !progress(kTriangulated + (1.0 - kTriangulated) * double(done) / double(triangles.size()))) {
            return fail("cancelled");
        }
        const std::optional<glm::dvec3> face_normal = unit(t.face);
        const glm::dvec3 fallback = face_normal.value_or(glm::dvec3{0.0, 0.0, 1.0});
        for (const Corner& c : t.corners) {
            std::optional<glm::dvec3> n;
            if (c.normal >= 0) {
                const auto i = static_cast<std::size_t>(c.normal) * 3;
                n = unit(glm::dvec3{attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]});
            } else {
                n = unit(smooth[static_cast<std::size_t>(c.position)]);
            }
            const glm::dvec3 normal = n.value_or(fallback);
            const glm::vec3 nf{static_cast<float>(normal.x), static_cast<float>(normal.y),
                               static_cast<float>(normal.z)};
            const VertexKey key{c.position, c.texcoord, float_bits(nf.x), float_bits(nf.y),
                                float_bits(nf.z)};
            const auto [it, inserted] =
                vertex_of.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
            if (inserted) {
                const glm::dvec3 p = (position(c.position) - centre) * scale;
                glm::vec2 uv{0.0f};
                if (c.texcoord >= 0) {
                    const auto i = static_cast<std::size_t>(c.texcoord) * 2;
                    uv = glm::vec2{static_cast<float>(attrib.texcoords[i]),
                                   static_cast<float>(attrib.texcoords[i + 1])};
                    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
                        return fail("a texture coordinate is not a finite number");
                    }
                }
                mesh.vertices.push_back(Vertex{
                    glm::vec3{static_cast<float>(p.x), static_cast<float>(p.y),
                              static_cast<float>(p.z)},
                    nf, uv});
            }
            mesh.indices.push_back(it->second);
        }
    }

    if (progress && !progress(1.0)) return fail("cancelled");
    result.mesh = std::move(mesh);
    return result;
}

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
