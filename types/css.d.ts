// A test page imports the stylesheets for esbuild to bundle beside its script.
declare module '*.css';
