#version 330 core
// Height-field surface: per-vertex position, normal and colour (colour map applied on the CPU).
// SPDX-License-Identifier: AGPL-3.0-or-later
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vViewPosition;
out vec3 vViewNormal;
out vec3 vColor;
out vec2 vGround; // local x, y: the fragment shader cuts the hole a finer patch fills

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vViewNormal = uNormalMatrix * aNormal;
  vColor = aColor;
  vGround = aPosition.xy;
  gl_Position = uProjection * viewPosition;
}
