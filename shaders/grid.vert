#version 330 core
// grid: the ground grid as one-pixel GL_LINES (the one width core profile and WebGL 2 both
// draw). A wide-line quad (line.vert) is two long slivers for llvmpipe, each touching the same
// pixel blocks across the pane; a line is one primitive. line.frag fades it with the radius.

layout(location = 0) in vec3 aPosition;  // world coordinates
layout(location = 1) in vec4 aColor;     // RGBA, alpha blended

uniform mat4 uModelViewProjection;  // P V M

out vec4 vColor;
out vec3 vPosition;  // line.frag's fade

void main() {
    vColor = aColor;
    vPosition = aPosition;
    gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
