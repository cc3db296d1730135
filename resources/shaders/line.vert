#version 330 core
// Overlay lines (isolines, constraints, the local-oracle ellipse): position and colour.
// SPDX-License-Identifier: AGPL-3.0-or-later
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;

uniform mat4 uModelView;
uniform mat4 uProjection;

out vec3 vColor;

void main() {
  vColor = aColor;
  vec4 p = uProjection * uModelView * vec4(aPosition, 1.0);
  p.z -= 2e-4 * p.w; // a little towards the eye, so lines on the surface stay visible
  gl_Position = p;
}
