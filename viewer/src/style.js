// The page's style sheet (inlined by the bundle: the page loads nothing).
export const STYLE = `
html, body { margin: 0; height: 100%; font: 13px/1.35 system-ui, sans-serif; color: #222; }
#cg-layout { display: grid; height: 100vh; grid-template-columns: 270px minmax(300px, 1fr) 420px; }
#cg-side { overflow-y: auto; padding: 10px 12px; background: #fafafa; border-right: 1px solid #ddd; }
#cg-view { position: relative; min-height: 320px; overflow: hidden; }
#cg-bottom { padding: 8px 12px; border-left: 1px solid #ddd; overflow-y: auto; background: #fafafa; }
#cg-bottom > div { margin-bottom: 12px; }
h1 { font-size: 16px; margin: 0 0 6px; } h2 { font-size: 13px; margin: 12px 0 4px; }
.cg-banner { padding: 6px 8px; border-radius: 4px; margin: 6px 0; }
.cg-ok { background: #e4f4e4; } .cg-aborted { background: #fbe3e3; color: #7a0000; }
.cg-swatch { display: inline-block; width: 12px; height: 12px; border-radius: 2px;
  vertical-align: middle; margin-right: 5px; border: 1px solid #0003; }
.cg-agent { margin: 4px 0; } .cg-agent label { margin-right: 8px; white-space: nowrap; }
table.cg-table { border-collapse: collapse; font-size: 12px; }
table.cg-table td, table.cg-table th { border: 1px solid #ddd; padding: 2px 6px; text-align: right; }
table.cg-table th { background: #f0f0f0; }
table.cg-table td:first-child, table.cg-table th:first-child { text-align: left; }
#cg-heatmap { cursor: crosshair; image-rendering: pixelated; border: 1px solid #ccc; }
#cg-tooltip { position: fixed; pointer-events: none; background: #222d; color: #fff; padding: 3px 6px;
  border-radius: 3px; font-size: 12px; display: none; z-index: 10; white-space: pre; }
button { font: inherit; padding: 3px 10px; }
select { max-width: 100%; font: inherit; }
#cg-bottom table { display: block; overflow-x: auto; max-width: 100%; }
.cg-ramp { height: 10px; width: 180px; border: 1px solid #0003;
  background: linear-gradient(to right, #440154, #3b528b, #21918c, #5ec962, #fde725); }
.cg-small { color: #666; font-size: 11px; }
`;
