"""SVG pictures of a table: cloth, pockets and numbered balls in their standard colours."""

TABLE_WIDTH = 1.116  # m, along x (spec §1)
TABLE_LENGTH = 2.236  # m, along y
BALL_RADIUS = 0.028575  # m
_IN_PLAY = (1, 2, 3, 4)  # STATIONARY, SPINNING, SLIDING, ROLLING (spec §3)
_COLOURS = ["#f4f1e8", "#f2c200", "#1450c8", "#d2201e", "#5b2a86", "#f07d12", "#0c8a3c",
            "#7a1c1c", "#111111"]
_POCKETS = [(0, 0), (0, TABLE_LENGTH / 2), (0, TABLE_LENGTH), (TABLE_WIDTH, TABLE_LENGTH),
            (TABLE_WIDTH, TABLE_LENGTH / 2), (TABLE_WIDTH, 0)]


def ball_colour(ball_id):
    """The standard colour of a ball: 1-8 solid, 9-15 the same colours striped, the cue white."""
    return _COLOURS[0] if ball_id == 0 else _COLOURS[(ball_id - 1) % 8 + 1]


def table_svg(table, px_per_m=200.0):
    """The table (north, y = L, at the top) as an SVG document string."""
    rail = 20.0
    width = TABLE_WIDTH * px_per_m + 2 * rail
    height = TABLE_LENGTH * px_per_m + 2 * rail

    def px(x):
        return rail + x * px_per_m

    def py(y):
        return rail + (TABLE_LENGTH - y) * px_per_m

    r = BALL_RADIUS * px_per_m
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}">',
        f'<rect width="{width:.1f}" height="{height:.1f}" fill="#5a3517"/>',
        f'<rect x="{rail}" y="{rail}" width="{TABLE_WIDTH * px_per_m:.1f}" '
        f'height="{TABLE_LENGTH * px_per_m:.1f}" fill="#0f6b3a"/>',
    ]
    for x, y in _POCKETS:
        parts.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="{0.055 * px_per_m:.1f}" '
                     'fill="#050505"/>')
    for ball in table.balls:
        if int(ball["state"]) not in _IN_PLAY:
            continue
        bid = int(ball["id"])
        cx, cy = px(float(ball["x"])), py(float(ball["y"]))
        fill = ball_colour(0) if bid >= 9 else ball_colour(bid)
        parts.append(f'<g class="ball" data-id="{bid}"><circle cx="{cx:.2f}" cy="{cy:.2f}" '
                     f'r="{r:.2f}" fill="{fill}" stroke="#000" stroke-width="0.5"/>')
        if bid >= 9:
            parts.append(f'<rect x="{cx - r:.2f}" y="{cy - 0.45 * r:.2f}" width="{2 * r:.2f}" '
                         f'height="{0.9 * r:.2f}" fill="{ball_colour(bid)}"/>')
        if bid > 0:
            parts.append(f'<text x="{cx:.2f}" y="{cy + 0.25 * r:.2f}" font-size="{0.7 * r:.1f}" '
                         f'text-anchor="middle" font-family="sans-serif">{bid}</text>')
        parts.append("</g>")
    parts.append("</svg>")
    return "".join(parts)
