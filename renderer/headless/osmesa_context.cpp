#include "renderer/headless/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <vector>

namespace phonglab {
namespace {

class OsmesaContext final : public HeadlessContext {
public:
    OsmesaContext() {
        const int attributes[] = {OSMESA_FORMAT,     OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 0,
                                  OSMESA_PROFILE,    OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                  OSMESA_CONTEXT_MINOR_VERSION, 3,
                                  0};
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (context_ == nullptr) {
            throw gl::GlError("OSMesa: could not create an OpenGL 3.3 core context "
                              "(OSMesaCreateContextAttribs failed)");
        }
        make_current();
    }
    ~OsmesaContext() override { OSMesaDestroyContext(context_); }
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    void make_current() override {
        // Rendering goes to framebuffer objects; the context's own buffer only has to exist.
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
            throw gl::GlError("OSMesa: OSMesaMakeCurrent failed");
        }
    }
    gl::GetProcAddress proc_loader() const override {
        return &OSMesaGetProcAddress;
    }
    std::string backend_name() const override { return "osmesa"; }

private:
    static constexpr int kSize = 4;
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_ = std::vector<unsigned char>(kSize * kSize * 4);
};

}  // namespace

std::unique_ptr<HeadlessContext> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace phonglab
