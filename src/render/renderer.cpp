#include "rigforge/render/renderer.hpp"

#include <memory>
#include <vector>

#include "gl.hpp"
#include "gl_program.hpp"
#include "overlay_geometry.hpp"

namespace rigforge {

namespace {

constexpr const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
layout(location = 3) in vec2 uv;
uniform mat4 viewProjection;
out vec3 vPosition;
out vec3 vNormal;
out vec4 vColor;
out vec2 vUv;
void main() {
  vPosition = position;
  vNormal = normal;
  vColor = color;
  vUv = uv;
  gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// Two-sided Lambert from a light at the eye, a little above; a zero normal means "flat: use the face's". A
// textured mesh multiplies its colour by the base-colour texture.
constexpr const char* kSurfaceFragment = R"(#version 330 core
in vec3 vPosition;
in vec3 vNormal;
in vec4 vColor;
in vec2 vUv;
uniform vec3 lightDirection;
uniform sampler2D baseColorTexture;
uniform int textured;
out vec4 fragColor;
void main() {
  vec3 n = dot(vNormal, vNormal) > 1e-8 ? vNormal : cross(dFdx(vPosition), dFdy(vPosition));
  float len = length(n);
  float diffuse = len > 0.0 ? abs(dot(n / len, lightDirection)) : 1.0;
  vec4 base = textured != 0 ? vColor * texture(baseColorTexture, vUv) : vColor;
  fragColor = vec4(base.rgb * (0.35 + 0.65 * diffuse), base.a);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform mat4 viewProjection;
out vec4 gColor;
void main() {
  gColor = color;
  gl_Position = viewProjection * vec4(position, 1.0);
}
)";

// Widens each line into a screen-aligned quad `lineWidth` pixels wide (core profile has no wide lines),
// after cutting it at a plane just in front of the eye.
constexpr const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewportSize;
uniform float lineWidth;
in vec4 gColor[];
out vec4 fColor;
void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  const float nearW = 1e-4;
  if (p0.w < nearW && p1.w < nearW) return;
  if (p0.w < nearW) p0 = mix(p0, p1, (nearW - p0.w) / (p1.w - p0.w));
  if (p1.w < nearW) p1 = mix(p1, p0, (nearW - p1.w) / (p0.w - p1.w));
  vec2 s0 = p0.xy / p0.w * viewportSize;
  vec2 s1 = p1.xy / p1.w * viewportSize;
  vec2 along = s1 - s0;
  along = dot(along, along) > 1e-12 ? normalize(along) : vec2(1.0, 0.0);
  vec2 offset = vec2(-along.y, along.x) * lineWidth / viewportSize;
  fColor = gColor[0]; gl_Position = p0 + vec4(offset * p0.w, 0.0, 0.0); EmitVertex();
  fColor = gColor[0]; gl_Position = p0 - vec4(offset * p0.w, 0.0, 0.0); EmitVertex();
  fColor = gColor[1]; gl_Position = p1 + vec4(offset * p1.w, 0.0, 0.0); EmitVertex();
  fColor = gColor[1]; gl_Position = p1 - vec4(offset * p1.w, 0.0, 0.0); EmitVertex();
  EndPrimitive();
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec4 fColor;
out vec4 fragColor;
void main() { fragColor = fColor; }
)";

constexpr float kGridLineWidth = 1.0f;  // pixels
constexpr float kAxisLineWidth = 3.0f;  // pixels

}  // namespace

struct Renderer::Impl {
  GLuint surfaceProgram = 0;
  GLuint lineProgram = 0;
  GLuint surfaceArray = 0;
  GLuint surfaceVertices = 0;
  GLuint surfaceIndices = 0;
  GLuint lineArray = 0;
  GLuint lineVertices = 0;
  render_detail::TriangleBatch batch;
  render_detail::LineBatch gridLines;
  render_detail::LineBatch axisLines;
  render_detail::LineBatch sceneLines;
  // The base-colour textures uploaded so far, each kept while a draw uses its image (holding the image keeps
  // its address from being reused by another).
  struct UploadedTexture {
    std::shared_ptr<const RgbaImage> image;
    GLuint name = 0;
    bool used = false;
  };
  std::vector<UploadedTexture> textures;

  ~Impl() {
    for (const UploadedTexture& texture : textures) glDeleteTextures(1, &texture.name);
    glDeleteBuffers(1, &surfaceVertices);
    glDeleteBuffers(1, &surfaceIndices);
    glDeleteBuffers(1, &lineVertices);
    glDeleteVertexArrays(1, &surfaceArray);
    glDeleteVertexArrays(1, &lineArray);
    glDeleteProgram(surfaceProgram);
    glDeleteProgram(lineProgram);
  }

  void drawBatch() {
    if (batch.indices.empty()) return;
    glBindVertexArray(surfaceArray);
    glBindBuffer(GL_ARRAY_BUFFER, surfaceVertices);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch.vertices.size() * sizeof(float)),
                 batch.vertices.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(batch.indices.size() * sizeof(std::uint32_t)), batch.indices.data(),
                 GL_STREAM_DRAW);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(batch.indices.size()), GL_UNSIGNED_INT, nullptr);
  }

  // The texture of `image`, uploaded at its first use (RGBA8, mipmapped, repeating).
  GLuint textureOf(const std::shared_ptr<const RgbaImage>& image) {
    for (UploadedTexture& texture : textures) {
      if (texture.image == image) {
        texture.used = true;
        return texture.name;
      }
    }
    UploadedTexture& added = textures.emplace_back();
    added.image = image;
    added.used = true;
    glGenTextures(1, &added.name);
    glBindTexture(GL_TEXTURE_2D, added.name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image->width, image->height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image->pixels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return added.name;
  }

  // Deletes the textures the last draw did not use and clears the marks for the next.
  void dropUnusedTextures() {
    std::erase_if(textures, [](const UploadedTexture& texture) {
      if (!texture.used) glDeleteTextures(1, &texture.name);
      return !texture.used;
    });
    for (UploadedTexture& texture : textures) texture.used = false;
  }

  void drawLines(const render_detail::LineBatch& lines, float width) {
    if (lines.vertexCount() == 0) return;
    glUniform1f(glGetUniformLocation(lineProgram, "lineWidth"), width);
    glBindVertexArray(lineArray);
    glBindBuffer(GL_ARRAY_BUFFER, lineVertices);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.vertices.size() * sizeof(float)),
                 lines.vertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, lines.vertexCount());
  }
};

Result<std::unique_ptr<Renderer>> Renderer::create() {
  auto impl = std::make_unique<Impl>();
  Result<GLuint> surface = render_detail::buildProgram("surface", kSurfaceVertex, nullptr, kSurfaceFragment);
  if (!surface) return surface.error();
  impl->surfaceProgram = *surface;
  Result<GLuint> line = render_detail::buildProgram("line", kLineVertex, kLineGeometry, kLineFragment);
  if (!line) return line.error();
  impl->lineProgram = *line;

  constexpr GLsizei kSurfaceStride = render_detail::TriangleBatch::kFloatsPerVertex * sizeof(float);
  glGenVertexArrays(1, &impl->surfaceArray);
  glGenBuffers(1, &impl->surfaceVertices);
  glGenBuffers(1, &impl->surfaceIndices);
  glBindVertexArray(impl->surfaceArray);
  glBindBuffer(GL_ARRAY_BUFFER, impl->surfaceVertices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl->surfaceIndices);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kSurfaceStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kSurfaceStride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, kSurfaceStride, reinterpret_cast<void*>(6 * sizeof(float)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, kSurfaceStride,
                        reinterpret_cast<void*>(10 * sizeof(float)));

  constexpr GLsizei kLineStride = render_detail::LineBatch::kFloatsPerVertex * sizeof(float);
  glGenVertexArrays(1, &impl->lineArray);
  glGenBuffers(1, &impl->lineVertices);
  glBindVertexArray(impl->lineArray);
  glBindBuffer(GL_ARRAY_BUFFER, impl->lineVertices);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kLineStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kLineStride, reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    return makeError(
        ErrorCode::kUnsupported,
        "expected the renderer's buffers to be created, found GL error " + std::to_string(error));
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Renderer::~Renderer() = default;

void Renderer::draw(const Scene& scene, const Camera& camera, int width, int height) {
  Impl& impl = *impl_;
  const Mat4 viewProjection = camera.projection * camera.view;
  const Vec3 towardsEye = camera.view.block<1, 3>(2, 0).transpose();
  const Vec3 up = camera.view.block<1, 3>(1, 0).transpose();
  const Vec3 light = (towardsEye + 0.35f * up).normalized();

  glViewport(0, 0, width, height);
  glClearColor(scene.background.x(), scene.background.y(), scene.background.z(), scene.background.w());
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  impl.gridLines.vertices.clear();
  impl.axisLines.vertices.clear();
  render_detail::appendGrid(scene.grid, impl.gridLines, impl.axisLines);
  glUseProgram(impl.lineProgram);
  glUniformMatrix4fv(glGetUniformLocation(impl.lineProgram, "viewProjection"), 1, GL_FALSE,
                     viewProjection.data());
  glUniform2f(glGetUniformLocation(impl.lineProgram, "viewportSize"), static_cast<float>(width),
              static_cast<float>(height));
  impl.drawLines(impl.gridLines, kGridLineWidth);
  impl.drawLines(impl.axisLines, kAxisLineWidth);

  glUseProgram(impl.surfaceProgram);
  glUniformMatrix4fv(glGetUniformLocation(impl.surfaceProgram, "viewProjection"), 1, GL_FALSE,
                     viewProjection.data());
  glUniform3f(glGetUniformLocation(impl.surfaceProgram, "lightDirection"), light.x(), light.y(), light.z());
  glUniform1i(glGetUniformLocation(impl.surfaceProgram, "baseColorTexture"), 0);
  const GLint textured = glGetUniformLocation(impl.surfaceProgram, "textured");
  glActiveTexture(GL_TEXTURE0);
  for (const SceneMesh& mesh : scene.meshes) {
    const bool hasTexture = mesh.baseColorTexture && !mesh.baseColorTexture->empty() &&
                            mesh.texcoords.size() == mesh.positions.size();
    glUniform1i(textured, hasTexture ? 1 : 0);
    if (hasTexture) glBindTexture(GL_TEXTURE_2D, impl.textureOf(mesh.baseColorTexture));
    impl.batch.clear();
    render_detail::appendMesh(mesh, impl.batch);
    impl.drawBatch();
  }
  glUniform1i(textured, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  impl.dropUnusedTextures();

  if (!scene.lines.empty()) {
    glUseProgram(impl.lineProgram);
    for (const SceneLines& lines : scene.lines) {
      impl.sceneLines.vertices.clear();
      for (size_t i = 0; i + 1 < lines.segments.size(); i += 2) {
        impl.sceneLines.addLine(lines.segments[i], lines.segments[i + 1], lines.color);
      }
      impl.drawLines(impl.sceneLines, lines.width);
    }
    glUseProgram(impl.surfaceProgram);
  }

  glClear(GL_DEPTH_BUFFER_BIT);
  impl.batch.clear();
  for (const SceneSkeleton& skeleton : scene.skeletons) render_detail::appendSkeleton(skeleton, impl.batch);
  for (const SceneMarker& marker : scene.markers) render_detail::appendMarker(marker, impl.batch);
  impl.drawBatch();
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace rigforge
