#version 330 core
// Grey-scale slice; texels with alpha 0 (no-data) are not drawn.
// SPDX-License-Identifier: AGPL-3.0-or-later
in vec2 vTexCoord;

uniform sampler2D uSlice;

out vec4 fragColor;

void main() {
  vec4 texel = texture(uSlice, vTexCoord);
  if (texel.a < 0.5) discard;
  fragColor = vec4(texel.rgb, 1.0);
}
