// shaders/common/planePoint.glsl — Levels 1–2: where a pixel of a flat figure sits in the field.
/* use: vec2 planePoint(vec2 fragCoord, vec2 resolution, float halfHeight) — the field point under a pixel:
   the origin in the centre, y up, the canvas height spanning [-halfHeight, halfHeight] */
vec2 planePoint(vec2 fragCoord, vec2 resolution, float halfHeight) {
    return (2.0 * fragCoord - resolution) / resolution.y * halfHeight;
}
