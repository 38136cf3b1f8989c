#pragma once
// GLSL 3.30 core sources of the viewport's two programs: lit surfaces and coloured lines.

namespace dojo::widgets::shaders {

/// Surfaces: transforms position and normal to world space for lighting.
inline constexpr const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProjection;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
out vec3 vWorldPosition;
out vec3 vNormal;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProjection * world;
}
)";

/// Surfaces: Blinn–Phong with one sun, a weak headlight and a sky/ground ambient; both faces lit;
/// `uFlat` blends towards the unlit colour (gizmo handles), `uHighlight` towards `uHighlightColor`
/// (selection or warning tint); alpha is the colour's own (blended only in the translucent pass).
inline constexpr const char* kSurfaceFragment = R"(#version 330 core
in vec3 vWorldPosition;
in vec3 vNormal;
uniform vec4 uColor;
uniform vec3 uEye;
uniform vec3 uLightDirection;
uniform float uHighlight;
uniform vec3 uHighlightColor;
uniform float uFlat;
out vec4 fragColor;
void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vWorldPosition);
  vec3 l = normalize(uLightDirection);
  float diffuse = max(dot(n, l), 0.0);
  float headlight = max(dot(n, v), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), 48.0) : 0.0;
  float ambient = 0.16 + 0.10 * (0.5 + 0.5 * n.z);
  vec3 color = uColor.rgb * (ambient + 0.62 * diffuse + 0.22 * headlight) + vec3(0.35) * specular;
  color = mix(color, uColor.rgb, uFlat);
  color = mix(color, uHighlightColor, uHighlight);
  fragColor = vec4(color, uColor.a);
}
)";

/// Lines: per-vertex colour, placed by a model matrix.
inline constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uViewProjection;
uniform mat4 uModel;
out vec3 vColor;
void main() {
  vColor = aColor;
  gl_Position = uViewProjection * uModel * vec4(aPosition, 1.0);
}
)";

/// Lines: the interpolated colour.
inline constexpr const char* kLineFragment = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";

}  // namespace dojo::widgets::shaders
