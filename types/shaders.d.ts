// Importing a shader entry file yields it linked at build time (scripts/shader-plugin.mjs).
declare module '*.frag' {
    const linked: import('../lib/glsl/link.ts').LinkedShader;
    export default linked;
}
declare module '*.vert' {
    const linked: import('../lib/glsl/link.ts').LinkedShader;
    export default linked;
}
