#version 330 core
// line: the grid, the cube's edges and the trail, widened to screen-space quads by line.geom.

layout(location = 0) in vec3 aPosition;  // object (or world) coordinates
layout(location = 1) in vec4 aColor;     // RGBA, alpha blended

uniform mat4 uModelViewProjection;  // P V M

out vec4 vColor;

void main() {
    vColor = aColor;
    gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
