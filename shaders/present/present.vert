#version 450 core
// present, vertex stage: one triangle covering the viewport, uv in [0, 1] over the screen.
out vec2 vScreenUv;

void main() {
    const vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vScreenUv = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
