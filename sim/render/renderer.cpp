#include "sim/render/renderer.hpp"

#include "sim/render/shading_mesh.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

namespace graspsim {
namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position_M;
layout(location = 1) in vec3 normal_M;
uniform mat4 model;
uniform mat4 view_projection;
out vec3 p_W;
out vec3 n_W;
void main() {
  vec4 p = model * vec4(position_M, 1.0);
  p_W = p.xyz;
  n_W = mat3(model) * normal_M;
  gl_Position = view_projection * p;
}
)";

// Normals from shading_mesh (smooth across bends, sharp across creases; the triangle's own where there is none);
// both faces lit; a key light over the camera's shoulder, a weaker fill light and Blinn-Phong highlights.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 p_W;
in vec3 n_W;
uniform vec4 colour;
uniform vec3 eye_W;
uniform vec3 key_W;
uniform vec3 fill_W;
out vec4 frag;
void main() {
  vec3 to_eye = normalize(eye_W - p_W);
  vec3 face = normalize(cross(dFdx(p_W), dFdy(p_W)));
  if (dot(face, to_eye) < 0.0) face = -face;
  vec3 n = length(n_W) > 1e-6 ? normalize(n_W) : face;
  if (dot(n, to_eye) < 0.0) n = -n;
  float key = max(dot(n, key_W), 0.0);
  float fill = max(dot(n, fill_W), 0.0);
  float specular = pow(max(dot(n, normalize(key_W + to_eye)), 0.0), 32.0);
  vec3 rgb = colour.rgb * (0.28 + 0.62 * key + 0.22 * fill) + vec3(0.25 * specular);
  frag = vec4(min(rgb, vec3(1.0)), colour.a);
}
)";

struct GpuMesh {
  std::weak_ptr<const TriangleMesh> source;
  GLuint vao = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
  bool closed = false;  // back faces hidden from outside: culled when drawn opaque
};

// Meshes larger than this are drawn from a simplified copy (shading_mesh.hpp): a 640 x 480 picture has no room
// for more, and llvmpipe's cost grows with every triangle set up.
constexpr std::size_t kMaxDrawnTriangles = 20000;

GLuint compile(GLenum kind, const char* text) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 2048> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw std::runtime_error(std::string("render: shader does not compile: ") + log.data());
  }
  return shader;
}

// One OSMesa context per thread, with its program, framebuffers and uploaded meshes.
class ThreadContext {
 public:
  ThreadContext() {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                              OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("render: OSMesaCreateContextAttribs gave no OpenGL 3.3 core context");
    resize(16, 16, 1);
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("render: shader program does not link");
    glDeleteShader(vs);
    glDeleteShader(fs);
    for (const char* name : {"model", "view_projection", "colour", "eye_W", "key_W", "fill_W"})
      uniforms_[name] = glGetUniformLocation(program_, name);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples_);
  }
  ~ThreadContext() { OSMesaDestroyContext(context_); }
  ThreadContext(const ThreadContext&) = delete;
  ThreadContext& operator=(const ThreadContext&) = delete;

  // Makes the context current on a buffer of this size and (re)makes the multisampled framebuffer.
  void resize(int width, int height, int samples) {
    if (width != width_ || height != height_) {
      buffer_.assign(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
      width_ = width, height_ = height;
      current_ = false;
    }
    if (!current_) {
      if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
        throw std::runtime_error("render: OSMesaMakeCurrent failed");
      current_ = true;
    }
    samples = std::clamp(samples, 1, std::max(1, max_samples_));
    if (framebuffer_ && fb_width_ == width && fb_height_ == height && fb_samples_ == samples) return;
    if (framebuffer_) {
      glDeleteFramebuffers(1, &framebuffer_);
      glDeleteRenderbuffers(2, renderbuffers_.data());
    }
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(2, renderbuffers_.data());
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("render: the multisampled framebuffer is incomplete");
    fb_width_ = width, fb_height_ = height, fb_samples_ = samples;
  }

  // The mesh's vertex array, uploaded on first use (positions and crease-aware normals, as floats).
  const GpuMesh& upload(const std::shared_ptr<const TriangleMesh>& mesh) {
    auto it = meshes_.find(mesh.get());
    if (it != meshes_.end() && it->second.source.lock() == mesh) return it->second;
    if (it != meshes_.end()) release(it);
    const TriangleMesh drawn = simplified_for_drawing(*mesh, kMaxDrawnTriangles);
    const ShadingMesh m = shading_mesh(drawn);
    std::vector<float> vertices;
    vertices.reserve(2 * m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); i += 3) {
      vertices.insert(vertices.end(), m.positions.begin() + static_cast<std::ptrdiff_t>(i), m.positions.begin() + static_cast<std::ptrdiff_t>(i + 3));
      vertices.insert(vertices.end(), m.normals.begin() + static_cast<std::ptrdiff_t>(i), m.normals.begin() + static_cast<std::ptrdiff_t>(i + 3));
    }
    const std::vector<std::uint32_t>& indices = m.indices;
    GpuMesh gpu;
    gpu.source = mesh;
    gpu.index_count = static_cast<GLsizei>(indices.size());
    gpu.closed = is_closed_and_oriented(drawn);
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    glGenBuffers(1, &gpu.vertex_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &gpu.index_buffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.index_buffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    return meshes_[mesh.get()] = gpu;
  }

  // Frees the meshes whose owners are gone (their addresses may be reused by new meshes).
  void release_expired() {
    for (auto it = meshes_.begin(); it != meshes_.end();) {
      if (it->second.source.expired()) it = release(it);
      else ++it;
    }
  }

  GLuint program() const { return program_; }
  GLint uniform(const char* name) const { return uniforms_.at(name); }
  GLuint framebuffer() const { return framebuffer_; }
  const std::vector<unsigned char>& buffer() const { return buffer_; }

 private:
  std::map<const TriangleMesh*, GpuMesh>::iterator release(std::map<const TriangleMesh*, GpuMesh>::iterator it) {
    glDeleteVertexArrays(1, &it->second.vao);
    glDeleteBuffers(1, &it->second.vertex_buffer);
    glDeleteBuffers(1, &it->second.index_buffer);
    return meshes_.erase(it);
  }

  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  int width_ = 0, height_ = 0;
  bool current_ = false;
  GLuint program_ = 0;
  std::map<std::string, GLint> uniforms_;
  GLint max_samples_ = 1;
  GLuint framebuffer_ = 0;
  std::array<GLuint, 2> renderbuffers_{};
  int fb_width_ = 0, fb_height_ = 0, fb_samples_ = 0;
  std::map<const TriangleMesh*, GpuMesh> meshes_;
};

ThreadContext& thread_context() {
  thread_local std::unique_ptr<ThreadContext> context;
  if (!context) context = std::make_unique<ThreadContext>();
  return *context;
}

std::array<float, 16> to_gl(const Eigen::Matrix4d& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[static_cast<std::size_t>(4 * c + r)] = static_cast<float>(m(r, c));
  return out;
}

}  // namespace

Image render(const RenderScene& scene, const Camera& camera, const RenderOptions& options) {
  check_image_size(options.width, options.height, "render size");
  ThreadContext& gl = thread_context();
  gl.resize(options.width, options.height, options.samples);
  gl.release_expired();

  const double aspect = static_cast<double>(options.width) / options.height;
  const Eigen::Matrix4d view = view_matrix(camera);
  const std::array<float, 16> view_projection = to_gl(projection_matrix(camera, aspect) * view);
  // Lights fixed to the camera (key over the shoulder, fill from the lower left), so every view is lit.
  const Eigen::Matrix3d R_WC = view.block<3, 3>(0, 0).transpose();
  const Eigen::Vector3f key = (R_WC * Eigen::Vector3d(0.45, 0.75, 0.6).normalized()).cast<float>();
  const Eigen::Vector3f fill = (R_WC * Eigen::Vector3d(-0.6, -0.3, 0.5).normalized()).cast<float>();
  const Eigen::Vector3f eye = camera.eye_W.cast<float>();

  glBindFramebuffer(GL_FRAMEBUFFER, gl.framebuffer());
  glViewport(0, 0, options.width, options.height);
  glClearColor(static_cast<float>(scene.background.x()), static_cast<float>(scene.background.y()),
               static_cast<float>(scene.background.z()), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glUseProgram(gl.program());
  glUniformMatrix4fv(gl.uniform("view_projection"), 1, GL_FALSE, view_projection.data());
  glUniform3fv(gl.uniform("eye_W"), 1, eye.data());
  glUniform3fv(gl.uniform("key_W"), 1, key.data());
  glUniform3fv(gl.uniform("fill_W"), 1, fill.data());

  auto draw = [&](const RenderItem& item) {
    const GpuMesh& mesh = gl.upload(item.mesh);
    const std::array<float, 16> model = to_gl(item.X_WM.matrix());
    const Eigen::Vector4f colour = item.rgba.cast<float>();
    glUniformMatrix4fv(gl.uniform("model"), 1, GL_FALSE, model.data());
    glUniform4fv(gl.uniform("colour"), 1, colour.data());
    if (mesh.closed && item.rgba[3] >= 1.0) glEnable(GL_CULL_FACE);
    else glDisable(GL_CULL_FACE);
    glBindVertexArray(mesh.vao);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  };
  std::vector<const RenderItem*> translucent;
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  for (const RenderItem& item : scene.items) {
    if (!item.mesh || item.mesh->triangles.empty()) continue;
    if (item.rgba[3] < 1.0) translucent.push_back(&item);
    else draw(item);
  }
  // Back to front by the distance of each item's origin (its mesh's first vertex for meshes made in W).
  auto depth = [&](const RenderItem* item) {
    const Eigen::Vector3d p = item->X_WM * item->mesh->vertices.front();
    return (p - camera.eye_W).squaredNorm();
  };
  std::stable_sort(translucent.begin(), translucent.end(),
                   [&](const RenderItem* a, const RenderItem* b) { return depth(a) > depth(b); });
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const RenderItem* item : translucent) draw(*item);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);

  // Resolve the samples into OSMesa's buffer (framebuffer 0); the buffer holds the picture after glFinish.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glFinish();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw std::runtime_error("render: OpenGL error " + std::to_string(error));

  Image image;
  image.width = options.width;
  image.height = options.height;
  image.rgba.resize(gl.buffer().size());
  const std::size_t row = 4 * static_cast<std::size_t>(options.width);
  for (int y = 0; y < options.height; ++y)  // OSMesa's rows are bottom-up
    std::memcpy(image.rgba.data() + row * static_cast<std::size_t>(y),
                gl.buffer().data() + row * static_cast<std::size_t>(options.height - 1 - y), row);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  if (scene.border) {
    const int thickness = std::max(3, std::min(options.width, options.height) / 80);
    paint_border(image, {scene.border->x(), scene.border->y(), scene.border->z()}, thickness);
  }
  return image;
}

std::string renderer_info() {
  ThreadContext& gl = thread_context();
  gl.resize(16, 16, 1);
  const auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_RENDERER) + "; " + text(GL_VERSION);
}

}  // namespace graspsim
