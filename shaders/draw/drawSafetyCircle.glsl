// shaders/draw/drawSafetyCircle.glsl — Level 3: one step of a march as the stepper shows it.
/* use: vec3 drawSafetyCircle(vec3 color, vec2 p, vec2 centre, float radius, float mark, float pixel) —
   the step's safety circle (a faint yellow disc with a yellow rim) and the dot at its centre; mark is
   the size of one CSS pixel, pixel the drawing buffer's, in the picture's units */
#include "drawLine.glsl"

const vec3 SAFETY_YELLOW = vec3(0.961, 0.835, 0.278);
const vec3 SAFETY_DOT_RIM = vec3(0.055, 0.067, 0.090);

// The widths are the drawing layer's strokes less the half pixel drawLine's soft edge adds.
vec3 drawSafetyCircle(vec3 color, vec2 p, vec2 centre, float radius, float mark, float pixel) {
    float r = length(p - centre);
    color = drawLine(color, vec4(SAFETY_YELLOW, 0.10), r - radius, 0.0, pixel);
    color = drawLine(color, vec4(SAFETY_YELLOW, 0.95), abs(r - radius), 0.35 * mark, pixel);
    color = drawLine(color, vec4(SAFETY_DOT_RIM, 1.0), r, 3.5 * mark, pixel);
    return drawLine(color, vec4(SAFETY_YELLOW, 1.0), r, 1.5 * mark, pixel);
}
