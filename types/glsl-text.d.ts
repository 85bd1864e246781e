// A library file imported `with { type: 'text' }` is its source text (esbuild's text loader).
declare module '*.glsl' {
    const text: string;
    export default text;
}
