// How the benchmark's reports write numbers and tables in Markdown.
export const fixed = (x: number, digits = 2) => x.toFixed(digits);
export const pct = (x: number) => `${(100 * x).toFixed(1)} %`;

export function table(header: string[], body: (string | number)[][]): string {
    return [`| ${header.join(' | ')} |`, `| ${header.map(() => '---').join(' | ')} |`, ...body.map((r) => `| ${r.join(' | ')} |`)].join('\n');
}
