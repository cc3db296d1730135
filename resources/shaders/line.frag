#version 330 core
// Unlit overlay lines.
// SPDX-License-Identifier: AGPL-3.0-or-later
in vec3 vColor;

out vec4 fragColor;

void main() { fragColor = vec4(vColor, 1.0); }
