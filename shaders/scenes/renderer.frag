#version 300 es
// shaders/scenes/renderer.frag — widgets/renderer.ts (levels/4-light.html): the landing hero held
// still and assembled stage by stage; the widget compiles in only the stages switched on
// (lib/render/stages.ts). Twins: lib/scenes/hero.ts, lib/light.ts, lib/render/.
precision highp float;
// The reader's shadow knobs: the penumbra's k, the shadow march's steps and its start offset.
uniform float u_shadowK;
uniform int u_shadowSteps;
uniform float u_shadowOffset;
#define SHADOW_K u_shadowK
#define SHADOW_STEPS u_shadowSteps
#define SHADOW_OFFSET u_shadowOffset
#include "../fields/heroField.glsl"
#include "../render/heroShading.glsl"
#include "../render/heroMain.glsl"
