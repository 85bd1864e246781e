// shaders/render/heroMain.glsl — one pixel of the hero's picture: place the shapes at this moment,
// aim the pixel's ray from the hero's camera and render it. The entry file chooses the stages.
/* use: main() of hero.frag and renderer.frag; uniforms u_resolution, u_time. RAW_OUTPUT writes the
   primary march (t, steps, status) and the sun's shadow at its hit (OCCLUSION_OUTPUT: the occlusion);
   COST_OUTPUT writes map() evaluations by stage (marches, normals, shadow, occlusion), COST_VIEW paints their sum */
#include "../camera/pinholeRay.glsl"

uniform vec2 u_resolution;
uniform float u_time;
out vec4 fragColor;

void main() {
    placeShapes(u_time);
    float shorter = min(u_resolution.x, u_resolution.y);
    pixelAngle = 2.0 / (shorter * FOCAL);
    vec2 uv = (2.0 * gl_FragCoord.xy - u_resolution) / shorter;
    vec3 rd = pinholeRay(TARGET - EYE, uv, FOCAL);
#ifdef RAW_OUTPUT
    March m = raymarch(EYE, rd);
    float received = 0.0;
    if (m.status == MARCH_HIT) {
        vec3 p = EYE + m.t * rd;
        vec3 n = calcNormal(p, m.t);
#ifdef OCCLUSION_OUTPUT
#ifdef STAGE_OCCLUSION
        received = ambientOcclusion(p, n);
#endif
#else
#ifdef STAGE_HARD_SHADOW
        received = shadow(p, n, m.t);
#endif
#endif
    }
    fragColor = vec4(m.t, float(m.steps), float(m.status), received);
#else
    vec3 color = render(EYE, rd);
#ifdef COST_OUTPUT
    fragColor = evaluations;
#else
#ifdef COST_VIEW
    fragColor = vec4(costViewColor(), 1.0);
#else
    fragColor = vec4(finish(color), 1.0);
#endif
#endif
#endif
}
