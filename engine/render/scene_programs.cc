#include "engine/render/scene_programs.h"

namespace ukemi {
namespace {

const char* kMainVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
out vec3 v_world;
out vec3 v_normal;
out float v_fog;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  // Per vertex: per pixel it costs a quarter of the frame on llvmpipe.
  v_fog = 1.0 - exp(-max(length(u_eye - w.xyz) - 10.0, 0.0) * 0.03);
  gl_Position = u_view_proj * w;
}
)";

const char* kMainFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in float v_fog;
uniform vec4 u_color;
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec3 u_sky;
uniform vec3 u_lighting;  // ambient base, ambient sky, diffuse
uniform int u_grid;
uniform mat4 u_grid_from_world;
out vec4 frag;
float GridLine(vec2 g, float spacing) {
  vec2 d = abs(fract(g / spacing - 0.5) - 0.5) * spacing / max(fwidth(g), vec2(1e-6));
  return 1.0 - min(min(d.x, d.y), 1.0);
}
void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = u_eye - v_world;
  if (dot(n, to_eye) < 0.0) n = -n;  // Light whichever side faces the camera.
  vec3 albedo = u_color.rgb;
  if (u_grid == 1) {
    vec2 g = (u_grid_from_world * vec4(v_world, 1.0)).xy;
    albedo *= 1.0 - 0.18 * GridLine(g, 0.5) - 0.17 * GridLine(g, 1.0);
  }
  float ambient = u_lighting.x + u_lighting.y * (0.5 + 0.5 * n.z);
  vec3 c = albedo * (ambient + u_lighting.z * max(dot(n, u_light_dir), 0.0));
  frag = vec4(mix(c, u_sky, v_fog), u_color.a);
}
)";

// Casters flattened onto the receiver plane n·x = c along the light direction; the parts below
// the plane (or within 0.1 mm of it) cast nothing.
const char* kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform vec4 u_plane;  // n, c
uniform vec3 u_light_dir;
out float v_height;
void main() {
  vec3 w = (u_model * vec4(a_pos, 1.0)).xyz;
  v_height = dot(u_plane.xyz, w) - u_plane.w;
  gl_Position = u_view_proj * vec4(w - u_light_dir * (v_height / dot(u_plane.xyz, u_light_dir)), 1.0);
}
)";

const char* kShadowFragment = R"(#version 330 core
in float v_height;
uniform float u_factor;
out vec4 frag;
void main() {
  if (v_height < 1e-4) discard;
  frag = vec4(u_factor, u_factor, u_factor, 1.0);
}
)";

GLuint CompileShader(GLenum type, const char* source, std::string* log) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
    *log += buf;
  }
  return s;
}

GLuint Link(const char* vs, const char* fs, std::string* log) {
  const GLuint v = CompileShader(GL_VERTEX_SHADER, vs, log);
  const GLuint f = CompileShader(GL_FRAGMENT_SHADER, fs, log);
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
    *log += buf;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

}  // namespace

GLuint BuildMainProgram(std::string* log) { return Link(kMainVertex, kMainFragment, log); }
GLuint BuildShadowProgram(std::string* log) { return Link(kShadowVertex, kShadowFragment, log); }

}  // namespace ukemi
