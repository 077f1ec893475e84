// Drawing on the stage, in world units; every number comes from the core.

function color(name) {
  return getComputedStyle(document.documentElement).getPropertyValue(name).trim();
}

/** Stroke a curve through its exact Bézier form (toBezier), as d3-shape does. */
export function strokeCurve(ctx, curve, { width = 3, style = color("--curve") } = {}) {
  const v = curve.toBezier();
  const d = curve.dim;
  ctx.beginPath();
  ctx.moveTo(v[0], v[1]);
  for (let i = d; i + 3 * d <= v.length; i += 3 * d) {
    ctx.bezierCurveTo(v[i], v[i + 1], v[i + d], v[i + d + 1], v[i + 2 * d], v[i + 2 * d + 1]);
  }
  ctx.lineWidth = width / ctx.getTransform().a * (window.devicePixelRatio || 1);
  ctx.strokeStyle = style;
  ctx.stroke();
}

export function drawKeys(ctx, points, { radius = 6, selected = -1 } = {}) {
  const fill = color("--key");
  for (let i = 0; i < points.length; i++) {
    const [x, y] = points[i];
    ctx.beginPath();
    ctx.arc(x, y, i === selected ? radius * 1.4 : radius, 0, Math.PI * 2);
    ctx.fillStyle = fill;
    ctx.fill();
  }
}

/** The keyframed object: a rounded arrow at (x, y) pointing along `angle` (radians). */
export function drawObject(ctx, x, y, angle = 0, scale = 1) {
  ctx.save();
  ctx.translate(x, y);
  ctx.rotate(angle);
  ctx.scale(scale, scale);
  ctx.beginPath();
  ctx.moveTo(16, 0);
  ctx.lineTo(-10, 11);
  ctx.lineTo(-5, 0);
  ctx.lineTo(-10, -11);
  ctx.closePath();
  ctx.fillStyle = color("--object");
  ctx.fill();
  ctx.restore();
}
