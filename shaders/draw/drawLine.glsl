// shaders/draw/drawLine.glsl — Levels 1–2: inks a line over a picture, given the distance to it.
/* use: vec3 drawLine(vec3 color, vec4 ink, float distance, float halfWidth, float pixel) — blends ink
   (alpha = its opacity) where the distance is under halfWidth, with a one-pixel soft edge */
vec3 drawLine(vec3 color, vec4 ink, float distance, float halfWidth, float pixel) {
    return mix(color, ink.rgb, ink.a * (1.0 - smoothstep(halfWidth, halfWidth + pixel, distance)));
}
