// shaders/playground/mouseOrbit.glsl — the Shadertoy export's camera: the orbit the reader left,
// turned by the mouse while it is pressed, as a drag turns the figure's (widgets/parts/orbit-drag.ts;
// the eye is lib/scenes/fractals.ts orbitEye). Shadertoy's iMouse holds in xy where the pointer is
// while pressed and in zw where the press began, z positive while the button is down.
/* use: vec3 mouseOrbitEye(vec3 orbit, vec4 mouse, float perPixel, vec2 pitchRange) — the eye of an
   orbit (yaw, pitch, distance) round the origin, turned by perPixel radians per pixel dragged, its
   pitch kept within pitchRange. */

vec3 mouseOrbitEye(vec3 orbit, vec4 mouse, float perPixel, vec2 pitchRange) {
    // Dragging right turns the camera left, so the scene seems to turn with the pointer; up lowers it.
    vec2 turn = mouse.z > 0.0 ? (mouse.xy - abs(mouse.zw)) * perPixel : vec2(0.0);
    float yaw = orbit.x - turn.x;
    float pitch = clamp(orbit.y - turn.y, pitchRange.x, pitchRange.y);
    return orbit.z * vec3(cos(pitch) * sin(yaw), sin(pitch), cos(pitch) * cos(yaw));
}
