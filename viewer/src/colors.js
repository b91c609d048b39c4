// Colours shared by the 3-D view, the heatmap and the legend.
const AGENTS = [0x2659e6, 0x1fa64d, 0x9933cc, 0xe6b800, 0xe64d80, 0x00a3a3];
export const GO_COLOR = 0xff8c1a;
export const SELECTED_COLOR = 0xe6007a;
export const COLLISION_CSS = '#5b1a1a';
export const NOT_CLOSURE_CSS = '#d9d9d9';

export function agentColor(k) { return AGENTS[k % AGENTS.length]; }

export function css(hex) { return `#${hex.toString(16).padStart(6, '0')}`; }

// A viridis-like ramp: t in [0, 1] (low to high quality) to 0xRRGGBB.
const RAMP = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
export function qualityColor(t) {
  const x = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), 1) * (RAMP.length - 1);
  const i = Math.min(Math.floor(x), RAMP.length - 2);
  const f = x - i;
  const c = RAMP[i].map((v, n) => Math.round(v + f * (RAMP[i + 1][n] - v)));
  return (c[0] << 16) | (c[1] << 8) | c[2];
}
