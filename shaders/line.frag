#version 330 core
// line: the interpolated vertex colour.

in vec4 vColor;
out vec4 fragColor;

void main() {
    fragColor = vColor;
}
