//! Maps over a parameter plane: zone maps of the broaching and surf-riding simulations and
//! heat maps with iso-lines (marching squares) of the design sweeps.

use anyhow::Result;
use plotters::prelude::*;

use super::{err, labelled_line, legend, Series, ZONE_COLOURS};

/// A map of zones on a regular (x, y) grid: one cell per (x, y, zone index) of size dx × dy,
/// a legend of the zone names, and overlaid lines.
pub fn zone_map(
    title: &str,
    labels: (&str, &str),
    cells: &[(f64, f64, usize)],
    (dx, dy): (f64, f64),
    zone_names: &[&str],
    lines: &[Series],
) -> Result<String> {
    let (x0, x1) = cells
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| {
            (a.min(c.0), b.max(c.0))
        });
    let (y0, y1) = cells
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| {
            (a.min(c.1), b.max(c.1))
        });
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 20)).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(x0 - dx / 2.0..x1 + dx / 2.0, y0 - dy / 2.0..y1 + dy / 2.0)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(labels.0)
            .y_desc(labels.1)
            .y_label_formatter(&|v| crate::io::format_num(*v))
            .disable_mesh()
            .draw()
            .map_err(err)?;
        chart
            .draw_series(cells.iter().map(|&(x, y, z)| {
                Rectangle::new(
                    [(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)],
                    ZONE_COLOURS[z.min(3)].filled(),
                )
            }))
            .map_err(err)?;
        for (i, name) in zone_names.iter().enumerate() {
            let c = ZONE_COLOURS[i.min(3)];
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, y0), (x0, y0)],
                    c.filled(),
                )))
                .map_err(err)?
                .label(*name)
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], c.filled()));
        }
        for (i, s) in lines.iter().enumerate() {
            labelled_line(&mut chart, i + 3, &s.label, s.points.iter().copied())?;
        }
        legend(&mut chart, Some(SeriesLabelPosition::UpperRight))?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// Three significant digits for cell labels: 0.0123, 4.56, 78.9, 1.23e7.
fn short_num(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-2..1e4).contains(&a) {
        format!("{v:.2e}")
    } else {
        let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    }
}

/// Contour segments of `values[iy][ix]` over `xs` × `ys` at `level`, by marching squares with
/// linear interpolation along the cell edges (a saddle cell joins its crossings in edge order).
fn contour_segments(
    xs: &[f64],
    ys: &[f64],
    values: &[Vec<f64>],
    level: f64,
) -> Vec<((f64, f64), (f64, f64))> {
    let mut out = Vec::new();
    for iy in 0..ys.len().saturating_sub(1) {
        for ix in 0..xs.len().saturating_sub(1) {
            // Corners counter-clockwise from (ix, iy).
            let c = [
                (xs[ix], ys[iy], values[iy][ix]),
                (xs[ix + 1], ys[iy], values[iy][ix + 1]),
                (xs[ix + 1], ys[iy + 1], values[iy + 1][ix + 1]),
                (xs[ix], ys[iy + 1], values[iy + 1][ix]),
            ];
            if c.iter().any(|p| !p.2.is_finite()) {
                continue;
            }
            let mut hits = Vec::new();
            for k in 0..4 {
                let (a, b) = (c[k], c[(k + 1) % 4]);
                if (a.2 < level) != (b.2 < level) {
                    let t = (level - a.2) / (b.2 - a.2);
                    hits.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
                }
            }
            for pair in hits.chunks_exact(2) {
                out.push((pair[0], pair[1]));
            }
        }
    }
    out
}

/// A map of values on a grid: `values[iy][ix]` over `xs` × `ys`, each cell coloured on a
/// blue–yellow–red scale from the smallest to the largest value and labelled with its value,
/// with contour lines at six levels between them.
pub fn heatmap(
    title: &str,
    (x_label, y_label): (&str, &str),
    xs: &[f64],
    ys: &[f64],
    values: &[Vec<f64>],
) -> Result<String> {
    // Cell edges half-way between neighbouring values (the grid may be uneven).
    let edges = |v: &[f64]| -> Vec<f64> {
        if v.len() == 1 {
            let h = v[0].abs().max(1.0) * 0.05;
            return vec![v[0] - h, v[0] + h];
        }
        let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
        e.extend(v.windows(2).map(|w| 0.5 * (w[0] + w[1])));
        e.push(v[v.len() - 1] + 0.5 * (v[v.len() - 1] - v[v.len() - 2]));
        e
    };
    let (ex, ey) = (edges(xs), edges(ys));
    let finite = values.iter().flatten().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(*v), b.max(*v))
    });
    let colour = |v: f64| -> RGBColor {
        let t = if hi > lo {
            ((v - lo) / (hi - lo)).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let stops = [
            (49.0, 54.0, 149.0),
            (116.0, 173.0, 209.0),
            (254.0, 224.0, 144.0),
            (244.0, 109.0, 67.0),
            (165.0, 0.0, 38.0),
        ];
        let f = t * (stops.len() - 1) as f64;
        let i = (f.floor() as usize).min(stops.len() - 2);
        let u = f - i as f64;
        let mix = |a: f64, b: f64| (a + (b - a) * u).round() as u8;
        RGBColor(
            mix(stops[i].0, stops[i + 1].0),
            mix(stops[i].1, stops[i + 1].1),
            mix(stops[i].2, stops[i + 1].2),
        )
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (760, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(err)?;
        let (x0, x1) = (ex[0], ex[ex.len() - 1]);
        let (y0, y1) = (ey[0], ey[ey.len() - 1]);
        let mut chart = ChartBuilder::on(&root)
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&|v| crate::io::format_num(*v))
            .y_label_formatter(&|v| crate::io::format_num(*v))
            .disable_mesh()
            .draw()
            .map_err(err)?;
        for (iy, row) in values.iter().enumerate() {
            for (ix, v) in row.iter().enumerate() {
                let y = ys[iy];
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(ex[ix], ey[iy]), (ex[ix + 1], ey[iy + 1])],
                        colour(*v).filled(),
                    )))
                    .map_err(err)?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        short_num(*v),
                        (ex[ix] + 0.12 * (ex[ix + 1] - ex[ix]), y),
                        ("sans-serif", 11),
                    )))
                    .map_err(err)?;
            }
        }
        if hi > lo {
            for k in 1..=6 {
                let level = lo + (hi - lo) * k as f64 / 7.0;
                chart
                    .draw_series(
                        contour_segments(xs, ys, values, level)
                            .into_iter()
                            .map(|(a, b)| PathElement::new(vec![a, b], BLACK.stroke_width(1))),
                    )
                    .map_err(err)?;
            }
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contours_of_a_plane_are_straight_lines_at_the_level() {
        // v = x + y on a 3 × 3 grid: the level 2.5 crosses where x + y = 2.5.
        let xs = [0.0, 1.0, 2.0];
        let ys = [0.0, 1.0, 2.0];
        let v: Vec<Vec<f64>> = ys
            .iter()
            .map(|y| xs.iter().map(|x| x + y).collect())
            .collect();
        let segs = contour_segments(&xs, &ys, &v, 2.5);
        assert!(!segs.is_empty());
        for (a, b) in segs {
            assert!((a.0 + a.1 - 2.5).abs() < 1e-12 && (b.0 + b.1 - 2.5).abs() < 1e-12);
        }
        assert!(contour_segments(&xs, &ys, &v, 9.0).is_empty());
        assert_eq!(short_num(0.012345), "0.0123");
        assert_eq!(short_num(78.94), "78.9");
        assert_eq!(short_num(1.234e7), "1.23e7");
    }
}
