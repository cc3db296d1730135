#version 330 core
// Two-sided Blinn-Phong with a head light (slightly above and left of the eye) and a weak
// fill light, so relief reads at any camera angle.
// SPDX-License-Identifier: AGPL-3.0-or-later
in vec3 vViewPosition;
in vec3 vViewNormal;
in vec3 vColor;
in vec2 vGround;

uniform bool uFlat;        // wireframe pass: the vertex colour darkened, no lighting
uniform vec3 uFlatColor;   // multiplies the vertex colour
uniform vec4 uHole;        // local x0, y0, x1, y1 drawn by a finer patch instead (none: all 0)

out vec4 fragColor;

void main() {
  if (vGround.x > uHole.x && vGround.x < uHole.z && vGround.y > uHole.y && vGround.y < uHole.w) discard;
  if (uFlat) {
    fragColor = vec4(vColor * uFlatColor, 1.0);
    return;
  }
  vec3 n = normalize(vViewNormal);
  vec3 toEye = normalize(-vViewPosition);
  if (dot(n, toEye) < 0.0) n = -n; // two-sided: seen from below, light the underside
  vec3 key = normalize(vec3(-0.35, 0.55, 1.0));
  vec3 fill = normalize(vec3(0.6, -0.3, 0.4));
  float diffuse = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.2;
  float specular = pow(max(dot(n, normalize(key + toEye)), 0.0), 48.0) * 0.15;
  vec3 color = vColor * (0.18 + diffuse) + vec3(specular);
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
