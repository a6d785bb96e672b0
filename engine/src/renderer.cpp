// OSMesa: a GL 3.3 core context on llvmpipe. libOSMesa exports every gl*
// entry point, so GL_GLEXT_PROTOTYPES is enough and libGL is not linked
// (with libGL first, the calls would go to glvnd and draw nothing).

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "prehend/engine/recording.h"
#include "prehend/engine/renderer.h"

namespace prehend {
namespace {

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
uniform mat4 model;
out vec3 world_position;
out vec3 world_normal;
void main() {
  vec4 p = model * vec4(position, 1.0);
  world_position = p.xyz;
  world_normal = normalize(transpose(inverse(mat3(model))) * normal);
  gl_Position = view_projection * p;
})";

const char* kFragment = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
uniform vec4 color;
uniform vec3 eye;
out vec4 frag;
void main() {
  vec3 n = normalize(world_normal);
  vec3 v = normalize(eye - world_position);
  if (dot(n, v) < 0.0) n = -n;  // inner faces of open meshes
  vec3 key = normalize(vec3(0.4, 1.0, 0.6));
  vec3 fill = normalize(vec3(-0.6, 0.4, -0.5));
  float diffuse = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.25;
  float specular = pow(max(dot(n, normalize(key + v)), 0.0), 32.0) * 0.25;
  vec3 c = color.rgb * (0.25 + diffuse) + vec3(specular);
  frag = vec4(pow(c, vec3(1.0 / 2.2)), color.a);
})";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader: ") + log);
  }
  return s;
}

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fov_y_deg, float aspect, float near, float far) {
  const float t = 1.0f / std::tan(fov_y_deg * 3.14159265f / 360.0f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0f * far * near / (near - far);
  m(3, 2) = -1.0f;
  return m;
}

}  // namespace

struct Renderer::Impl {
  int width, height;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;
  GLuint program = 0, vao = 0;
  int samples = 0;
  GLuint fbo = 0, color_rb = 0, depth_rb = 0;  // multisampled target, resolved into OSMesa's buffer
  struct Gpu {
    GLuint vertices, normals, indices;
    GLsizei count;
  };
  // Static meshes stay on the GPU while someone else holds them; dynamic
  // ones (a frame's posed skin) reuse one set of buffers per slot.
  std::map<const DrawMesh*, std::pair<std::shared_ptr<const DrawMesh>, Gpu>> meshes;
  std::vector<Gpu> streams;

  static void fill(Gpu& g, const DrawMesh& mesh, GLenum usage) {
    glBindBuffer(GL_ARRAY_BUFFER, g.vertices);
    glBufferData(GL_ARRAY_BUFFER, mesh.positions.size() * sizeof(Eigen::Vector3f), mesh.positions.data(), usage);
    glBindBuffer(GL_ARRAY_BUFFER, g.normals);
    glBufferData(GL_ARRAY_BUFFER, mesh.normals.size() * sizeof(Eigen::Vector3f), mesh.normals.data(), usage);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(unsigned), mesh.indices.data(), usage);
    g.count = static_cast<GLsizei>(mesh.indices.size());
  }
  static Gpu make() {
    Gpu g{};
    glGenBuffers(1, &g.vertices);
    glGenBuffers(1, &g.normals);
    glGenBuffers(1, &g.indices);
    return g;
  }

  const Gpu& upload(const std::shared_ptr<const DrawMesh>& mesh) {
    if (auto it = meshes.find(mesh.get()); it != meshes.end()) return it->second.second;
    // Forget meshes nobody else holds any more.
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.first.use_count() > 1) {
        ++it;
        continue;
      }
      const Gpu& g = it->second.second;
      const GLuint buffers[] = {g.vertices, g.normals, g.indices};
      glDeleteBuffers(3, buffers);
      it = meshes.erase(it);
    }
    Gpu g = make();
    fill(g, *mesh, GL_STATIC_DRAW);
    return meshes.emplace(mesh.get(), std::make_pair(mesh, g)).first->second.second;
  }

  const Gpu& stream(std::size_t slot, const DrawMesh& mesh) {
    while (streams.size() <= slot) streams.push_back(make());
    fill(streams[slot], mesh, GL_STREAM_DRAW);
    return streams[slot];
  }
};

Renderer::Renderer(int width, int height, int samples) : impl_(std::make_unique<Impl>()) {
  impl_->width = width;
  impl_->height = height;
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl_->context) throw std::runtime_error("OSMesa could not create a GL 3.3 core context");
  impl_->buffer.resize(std::size_t(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa could not make its context current");
  impl_->program = glCreateProgram();
  glAttachShader(impl_->program, compile(GL_VERTEX_SHADER, kVertex));
  glAttachShader(impl_->program, compile(GL_FRAGMENT_SHADER, kFragment));
  glLinkProgram(impl_->program);
  glGenVertexArrays(1, &impl_->vao);
  // Anti-aliasing: a multisampled framebuffer, resolved by a blit.
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  impl_->samples = std::min(samples, int(max_samples));
  if (impl_->samples > 1) {
    glGenFramebuffers(1, &impl_->fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, impl_->fbo);
    glGenRenderbuffers(1, &impl_->color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, impl_->color_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, impl_->samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, impl_->color_rb);
    glGenRenderbuffers(1, &impl_->depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, impl_->depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, impl_->samples, GL_DEPTH24_STENCIL8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, impl_->depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) impl_->samples = 0;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
}

Renderer::~Renderer() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

Image Renderer::render(const DrawList& list) {
  Impl& r = *impl_;
  OSMesaMakeCurrent(r.context, r.buffer.data(), GL_UNSIGNED_BYTE, r.width, r.height);
  glBindFramebuffer(GL_FRAMEBUFFER, r.samples > 1 ? r.fbo : 0);
  glViewport(0, 0, r.width, r.height);
  glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(r.program);
  glBindVertexArray(r.vao);
  const Eigen::Matrix4f vp = perspective(list.camera.fov_y_deg, float(r.width) / float(r.height), 0.02f, 20.0f) *
                             look_at(list.camera.eye, list.camera.target);
  glUniformMatrix4fv(glGetUniformLocation(r.program, "view_projection"), 1, GL_FALSE, vp.data());
  glUniform3fv(glGetUniformLocation(r.program, "eye"), 1, list.camera.eye.data());
  const GLint model = glGetUniformLocation(r.program, "model"), color = glGetUniformLocation(r.program, "color");
  std::size_t slot = 0;
  // The scene, then the overlays over it (their own depth among themselves).
  for (int pass = 0; pass < 2; ++pass) {
  if (pass == 1) glClear(GL_DEPTH_BUFFER_BIT);
  for (const DrawItem& item : list.items) {
    if (item.overlay != (pass == 1)) continue;
    const Impl::Gpu& g = item.dynamic ? r.stream(slot++, *item.mesh) : r.upload(item.mesh);
    glBindBuffer(GL_ARRAY_BUFFER, g.vertices);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, g.normals);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    glUniformMatrix4fv(model, 1, GL_FALSE, item.world_from_mesh.data());
    glUniform4fv(color, 1, item.color.data());
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
  }
  }
  if (r.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, r.width, r.height, 0, 0, r.width, r.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  Image image{r.width, r.height, std::vector<std::uint8_t>(r.buffer.size())};
  const std::size_t row = std::size_t(r.width) * 4;
  for (int y = 0; y < r.height; ++y)  // OSMesa's buffer is bottom row first
    std::copy_n(r.buffer.data() + (r.height - 1 - y) * row, row, image.rgba.data() + y * row);
  return image;
}

void write_png(const std::string& path, const Image& image) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + tmp + "'");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("cannot write PNG '" + path + "'");
  }
  png_init_io(png, f);
  // Fast compression: frames are written by the hundred; level 1 with the
  // "sub" filter is about 4x faster than the default for 10-20 % more bytes.
  png_set_compression_level(png, 1);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.rgba.data() + std::size_t(y) * image.width * 4));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename '" + tmp + "'");
}

}  // namespace prehend
