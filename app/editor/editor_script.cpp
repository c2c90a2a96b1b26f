#include "app/editor/editor_script.hpp"

#include "core/scene/light_gizmo.hpp"
#include "core/scene/light_placement.hpp"

#include "core/support/file_read.hpp"
#include "core/scene/params.hpp"
#include "core/support/process_memory.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string_view>

namespace phonglab {
namespace {

const ParamSpec* find_param(const std::string& key) {
    for (const ParamSpec& spec : param_table()) {
        if (spec.key == key) return &spec;
    }
    return nullptr;
}

bool to_number(const std::string& word, double& out) {
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), out);
    return ec == std::errc{} && end == word.data() + word.size();
}

// A whole word that is an integer in [min, max].
bool to_int(const std::string& word, int min, int max, int& out) {
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), out);
    return ec == std::errc{} && end == word.data() + word.size() && out >= min && out <= max;
}

// A GL error as the editor shows it in the status bar (gl::GlError's text: "where: GL_...",
// with the KHR_debug messages after it).
bool shows_gl_error(const std::string& status) {
    for (const char* mark : {"GL_INVALID_", "GL_OUT_OF_MEMORY", "unknown GL error", "GL debug ("}) {
        if (status.find(mark) != std::string::npos) return true;
    }
    return false;
}

bool parse_size(const std::string& text, int& w, int& h) {
    const auto size = parse_image_size(text);
    if (size) std::tie(w, h) = *size;
    return size.has_value();
}

}  // namespace

Status EditorScript::check(const Line& line) const {
    const std::string& verb = line.words[0];
    const std::size_t args = line.words.size() - 1;
    const auto need = [&](bool ok, const std::string& usage) -> Status {
        if (ok) return {};
        return Error{"usage: " + usage};
    };
    int n = 0;
    if (verb == "wait") return need(args == 1 && to_int(line.words[1], 0, 1000000, n), "wait N (frames, 0 to 1000000)");
    if (verb == "set") {
        if (args < 2) return Error{"usage: set KEY X [Y Z]"};
        const ParamSpec* spec = find_param(line.words[1]);
        if (!spec) return Error{"unknown parameter \"" + line.words[1] + "\""};
        const std::size_t components = is_vector(spec->kind) ? 3 : 1;
        if (args - 1 != components) {
            return Error{std::string(spec->key) + " takes " + std::to_string(components) +
                         " number(s)"};
        }
        for (std::size_t i = 2; i < line.words.size(); ++i) {
            double v = 0;
            if (!to_number(line.words[i], v)) {
                return Error{"not a number: \"" + line.words[i] + "\""};
            }
        }
        return {};
    }
    if (verb == "terms") {
        const auto bit = [&](std::size_t i) { return line.words[i] == "0" || line.words[i] == "1"; };
        return need(args == 4 && bit(1) && bit(2) && bit(3) && bit(4), "terms D S A E (each 0 or 1)");
    }
    if (verb == "time-preview") {
        int w = 0, h = 0;
        return need((args == 1 || (args == 2 && parse_size(line.words[2], w, h))) &&
                        to_int(line.words[1], 1, 10000, n),
                    "time-preview N [WxH] (N draws, 1 to 10000)");
    }
    if (verb == "screenshot") {
        int w = 0, h = 0;
        return need(args == 1 || (args == 2 && parse_size(line.words[2], w, h)), "screenshot PATH [WxH]");
    }
    if (verb == "compare") {
        static const std::vector<std::string> modes{"side-by-side", "split", "flip", "b", "diff"};
        return need(args == 1 && std::find(modes.begin(), modes.end(), line.words[1]) != modes.end(),
                    "compare side-by-side|split|flip|b|diff");
    }
    if (verb == "diff-map") {
        return need(args == 1 && (line.words[1] == "abs" || line.words[1] == "flip"), "diff-map abs|flip");
    }
    if (verb == "pin-a" || verb == "clear-a" || verb == "measure-accuracy" || verb == "save-materials") {
        return need(args == 0, verb);
    }
    if (verb == "material") return {};  // the rest of the line is the name; none: the current material
    if (verb == "pick") {
        double v = 0;
        return need(args == 2 && to_number(line.words[1], v) && to_number(line.words[2], v),
                    "pick X Y (pixels of the preview's picture, y down)");
    }
    if (verb == "open" || verb == "save" || verb == "window-shot" || verb == "obj" || verb == "load-a" ||
        verb == "diff-shot" || verb == "memory" || verb == "materials-to") {
        return need(args == 1, verb + " PATH");
    }
    if (verb == "window-size") {
        int w = 0, h = 0;
        return need(args == 1 && parse_size(line.words[1], w, h) && w >= 320 && h >= 240,
                    "window-size WxH (at least 320x240)");
    }
    if (verb == "drop") return need(args >= 1, "drop PATH...");
    if (verb == "export") {
        return need(args == 2 && (line.words[1] == "mtl" || line.words[1] == "glsl" || line.words[1] == "threejs"),
                    "export mtl|glsl|threejs PATH");
    }
    if (verb == "drag-gizmo") {
        double dx = 0, dy = 0;
        const bool handle = args == 4 && (line.words[2] == "direction" || line.words[2] == "position" ||
                                          line.words[2] == "aim");
        return need(handle && to_int(line.words[1], 1, kMaxLights, n) && to_number(line.words[3], dx) &&
                        to_number(line.words[4], dy),
                    "drag-gizmo N direction|position|aim DX DY (light N from 1, pixels)");
    }
    if (verb == "add-light") {
        LightType type{};
        return need(args == 0 || (args == 1 && parse_light_type(line.words[1], type)),
                    "add-light [directional|point|spot|rect]");
    }
    if (verb == "apply-material") {
        return need(args == 1 || (args == 2 && line.words[2] == "with-lights"), "apply-material PATH [with-lights]");
    }
    if (verb == "recovery") {
        return need(args == 1 && (line.words[1] == "restore" || line.words[1] == "discard"),
                    "recovery restore|discard");
    }
    if (verb == "undo" || verb == "redo" || verb == "new" || verb == "quit" || verb == "quit!") {
        return need(args == 0, verb);
    }
    return Error{"unknown command \"" + verb + "\""};
}

Status EditorScript::load(const std::filesystem::path& path) {
    path_ = path;
    Result<std::string> file = read_regular_file(path, kMaxScriptBytes, "editor scripts");
    if (!file) return Error{path.string() + ": " + file.error().message};
    std::istringstream in(*file);
    std::string text;
    int number = 0;
    while (std::getline(in, text)) {
        ++number;
        std::istringstream words(text);
        Line line{number, {}};
        for (std::string w; words >> w;) line.words.push_back(w);
        if (line.words.empty() || line.words[0][0] == '#') continue;
        if (const Status checked = check(line); !checked) {
            return Error{path.string() + ":" + std::to_string(number) + ": " +
                         checked.error().message};
        }
        lines_.push_back(std::move(line));
    }
    return {};
}

namespace {

using Words = std::vector<std::string>;
using Step = EditorScript::Step;

// `set KEY X [Y Z]`: validated as a preset's value; material keys go to the material the
// Material panel edits (the current one, or the OBJ's selected one).
void run_set(const Words& words, ui::Editor& editor, const std::string& where, Step& step) {
    const ParamSpec& spec = *find_param(words[1]);
    glm::dvec3 v(0.0);
    for (std::size_t i = 2; i < words.size(); ++i) to_number(words[i], v[int(i - 2)]);
    const Status checked = is_vector(spec.kind) ? check_vec3(spec, v) : check_scalar(spec, v.x);
    if (!checked.ok()) {
        step.error = Error{where + std::string(spec.key) + ": " + checked.error().message};
    } else if (std::string_view(spec.key).starts_with("material.")) {
        Scene edited;
        edited.material = editor.edited_material();
        set_param(edited, spec.id, v);
        editor.edited_material() = edited.material;
    } else {
        set_param(editor.scene(), spec.id, v);
    }
}

// The OBJ's materials: `material [NAME]`, `pick X Y`, `save-materials`, `materials-to DIR`.
bool run_material_verb(const Words& words, ui::Editor& editor, const std::string& where, Step& step) {
    const std::string& verb = words[0];
    if (verb == "material") {
        std::string name;
        for (std::size_t i = 1; i < words.size(); ++i) name += (i > 1 ? " " : "") + words[i];
        if (name.empty()) {
            editor.select_material("");
        } else if (!editor.select_material(name)) {
            step.error = Error{where + "material: the model shown has no material \"" + name + "\""};
        }
    } else if (verb == "pick") {
        double x = 0, y = 0;
        to_number(words[1], x);
        to_number(words[2], y);
        step.commands.pick = ui::PickRequest{float(x), float(y), 0, 0};  // 0 x 0: the preview's size
    } else if (verb == "save-materials") {
        step.commands.save_materials = true;
    } else if (verb == "materials-to") {
        step.commands.materials_to_folder = std::filesystem::path(words[1]);
    } else {
        return false;
    }
    return true;
}

// The A/B comparison: `pin-a`, `clear-a`, `load-a`, `compare`, `diff-map`, `diff-shot`.
bool run_compare_verb(const Words& words, ui::Editor& editor, Step& step) {
    const std::string& verb = words[0];
    if (verb == "pin-a") {
        editor.pin_a();
    } else if (verb == "clear-a") {
        step.commands.clear_a = true;
    } else if (verb == "load-a") {
        step.commands.load_a = std::filesystem::path(words[1]);
    } else if (verb == "compare") {
        const std::string& m = words[1];
        editor.set_compare_mode(m == "side-by-side" ? ui::CompareMode::SideBySide
                                : m == "split"      ? ui::CompareMode::Split
                                : m == "flip"       ? ui::CompareMode::Flip
                                : m == "diff"       ? ui::CompareMode::Diff
                                                    : ui::CompareMode::Off);
    } else if (verb == "diff-map") {
        editor.set_diff_map(words[1] == "flip" ? ui::DiffMap::Flip : ui::DiffMap::Abs);
    } else if (verb == "diff-shot") {
        step.diff_shot = std::filesystem::path(words[1]);
    } else {
        return false;
    }
    return true;
}

// Files and the session: `obj`, `open`, `save`, `recovery`, `undo`, `redo`, `new`, `quit`, `quit!`.
bool run_session_verb(const Words& words, ui::Editor& editor, const std::string& where, Step& step) {
    const std::string& verb = words[0];
    if (verb == "obj") {
        step.commands.load_obj = std::filesystem::path(words[1]);
    } else if (verb == "open") {
        editor.open(words[1]);
    } else if (verb == "add-light") {
        // As the Light panel's add: the type named, else directional first and point after.
        std::vector<Light>& lights = editor.scene().lights;
        LightType type = lights.empty() ? LightType::Directional : LightType::Point;
        if (words.size() == 2) parse_light_type(words[1], type);
        if (lights.size() < std::size_t(kMaxLights)) {
            lights.push_back(new_light(lights, type));
        } else {
            step.error = Error{where + "add-light: the scene has " + std::to_string(kMaxLights) + " lights already"};
        }
    } else if (verb == "apply-material") {
        editor.apply_material(words[1], words.size() == 3);
    } else if (verb == "export") {
        const ui::ExportKind kind = words[1] == "mtl"    ? ui::ExportKind::Mtl
                                    : words[1] == "glsl" ? ui::ExportKind::Glsl
                                                         : ui::ExportKind::Threejs;
        step.commands.export_material = ui::Commands::Export{kind, std::filesystem::path(words[2])};
    } else if (verb == "drop") {
        editor.drop(std::vector<std::filesystem::path>(words.begin() + 1, words.end()));
    } else if (verb == "window-size") {
        std::pair<int, int> size;
        parse_size(words[1], size.first, size.second);
        step.window_size = size;
    } else if (verb == "drag-gizmo") {
        const GizmoHandle handle = words[2] == "direction" ? GizmoHandle::Direction
                                   : words[2] == "aim"     ? GizmoHandle::Aim
                                                           : GizmoHandle::Position;
        double dx = 0, dy = 0;
        to_number(words[3], dx);
        to_number(words[4], dy);
        if (!editor.drag_gizmo(std::stoi(words[1]) - 1, handle, dx, dy)) {
            step.error = Error{where + "drag-gizmo: light " + words[1] + " has no " + words[2] +
                               " handle on the picture"};
        }
    } else if (verb == "save") {
        step.commands.save = std::filesystem::path(words[1]);
    } else if (verb == "recovery") {
        const auto choice = words[1] == "restore" ? ui::RecoveryChoice::Restore : ui::RecoveryChoice::Discard;
        if (!editor.answer_recovery(choice)) {
            step.error = Error{where + "recovery: no recovery file was found at start"};
        }
    } else if (verb == "undo") {
        editor.undo();
    } else if (verb == "redo") {
        editor.redo();
    } else if (verb == "new") {
        editor.new_preset();
    } else if (verb == "quit") {
        editor.request_quit();
    } else if (verb == "quit!") {
        step.force_quit = true;
    } else {
        return false;
    }
    return true;
}

}  // namespace

EditorScript::Step EditorScript::step(ui::Editor& editor) {
    Step step;
    ++frame_;
    if (wait_ > 0) {
        --wait_;
        return step;
    }
    if (next_ >= lines_.size()) return step;
    const Line& line = lines_[next_++];
    const Words& words = line.words;
    const std::string& verb = words[0];
    const auto where = path_.string() + ":" + std::to_string(line.number) + ": ";
    if (run_material_verb(words, editor, where, step) || run_compare_verb(words, editor, step) ||
        run_session_verb(words, editor, where, step)) {
        return step;
    }
    if (verb == "wait") {
        wait_ = std::stoi(words[1]);
    } else if (verb == "set") {
        run_set(words, editor, where, step);
    } else if (verb == "terms") {
        TermSwitches& t = editor.scene().terms;
        t = {words[1] == "1", words[2] == "1", words[3] == "1", words[4] == "1"};
    } else if (verb == "screenshot") {
        ui::ScreenshotRequest shot = editor.screenshot_settings();
        shot.path = words[1];
        if (words.size() == 3) parse_size(words[2], shot.width, shot.height);
        step.commands.screenshot = shot;
    } else if (verb == "time-preview") {
        Step::Timing timing{std::stoi(words[1]), 0, 0};
        if (words.size() == 3) parse_size(words[2], timing.width, timing.height);
        step.time_preview = timing;
    } else if (verb == "window-shot") {
        step.window_shot = std::filesystem::path(words[1]);
    } else if (verb == "measure-accuracy") {
        step.commands.measure_accuracy = true;
    } else if (verb == "memory") {
        step.memory = Step::Memory{words[1], frame_, shows_gl_error(editor.status()) ? editor.status() : ""};
    }
    return step;
}

Status append_memory_sample(const EditorScript::Step::Memory& memory,
                            const std::vector<std::string>& gl_errors) {
    std::vector<std::string> errors = gl_errors;
    if (!memory.status.empty()) errors.push_back("status bar: " + memory.status);
    std::ofstream out(memory.path, std::ios::app);
    out << "frame " << memory.frame << " in_use_kib " << malloc_in_use_kib() << " resident_kib " << resident_kib()
        << " gl_errors " << errors.size() << '\n';
    for (std::string error : errors) {
        std::replace(error.begin(), error.end(), '\n', ' ');
        out << "gl-error: " << error << '\n';
    }
    out.flush();
    if (!out) return Error{memory.path.string() + ": cannot write the memory sample"};
    return {};
}

}  // namespace phonglab
