//! SVG bar charts of per-class scores, in the style of the dissertation's
//! Figures 6.4–6.7: for one metric, a group of bars per class (and `ALL`),
//! one bar per method, with a legend, axis ticks and labels; and line
//! charts ([`line_chart`]) such as the performance curves of Figures
//! 7.5–7.9 (one polyline of sorted values per method).
//!
//! The SVG is written by hand (no dependency) and is deterministic: the same
//! input gives the same bytes (coordinates are printed with one decimal).

use std::fmt::Write;

/// One method's bars: a value per category, `None` where it is undefined
/// (no bar is drawn, and a note by the legend says so).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// One value per category.
    pub values: Vec<Option<f64>>,
}

/// Colours of the series, in order (repeated past the eighth).
const PALETTE: [&str; 8] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#7f7f7f", "#17becf",
];

/// A "nice" tick step (1, 2, 2.5 or 5 times a power of ten) giving at most
/// seven intervals up to `max`. `max ≤ 0` or non-finite gives 0.2.
///
/// ```
/// assert_eq!(bfg_eval::charts::tick_step(0.66), 0.1);
/// assert_eq!(bfg_eval::charts::tick_step(1.0), 0.2);
/// assert_eq!(bfg_eval::charts::tick_step(13.0), 2.0);
/// assert_eq!(bfg_eval::charts::tick_step(20.0), 5.0);
/// ```
pub fn tick_step(max: f64) -> f64 {
    if !(max.is_finite() && max > 0.0) {
        return 0.2;
    }
    let raw = max / 7.0;
    let p = 10f64.powf(raw.log10().floor());
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        if m * p >= raw {
            return m * p;
        }
    }
    10.0 * p
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Renders a grouped bar chart as an SVG document.
///
/// `categories` label the groups along the x axis (rotated 40°); a dashed
/// line separates a last category named `ALL`. The y axis runs from 0 to
/// a multiple of [`tick_step`] at or above the largest value. Cost
/// O(categories × series). Negative or non-finite values are drawn as 0.
///
/// # Panics
/// If a series does not have one value per category.
///
/// ```
/// use bfg_eval::charts::{bar_chart, Series};
/// let s = vec![Series { name: "None".into(), values: vec![Some(0.5), None] }];
/// let svg = bar_chart("1 - RI", "1 - Rand Index", &["Ant".into(), "ALL".into()], &s);
/// assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
/// assert_eq!(svg.matches("<rect class=\"bar\"").count(), 1);
/// ```
pub fn bar_chart(title: &str, y_label: &str, categories: &[String], series: &[Series]) -> String {
    for s in series {
        assert_eq!(
            s.values.len(),
            categories.len(),
            "series {} has {} values for {} categories",
            s.name,
            s.values.len(),
            categories.len()
        );
    }
    let (left, right, top, bottom) = (70.0, 20.0, 80.0, 90.0);
    // Wide enough for the legend (about 7 px a character), the note about
    // missing bars and the title; groups at least 56 px wide.
    let legend_w: f64 = series
        .iter()
        .map(|ser| 34.0 + 7.0 * ser.name.chars().count() as f64)
        .sum::<f64>()
        + 140.0;
    let title_w = 9.0 * title.chars().count() as f64;
    let cats = categories.len().max(1) as f64;
    let group_w = (56.0f64).max(legend_w.max(title_w) / cats);
    let plot_w = group_w * cats;
    let plot_h = 300.0;
    let width = left + plot_w + right;
    let height = top + plot_h + bottom;
    let max = series
        .iter()
        .flat_map(|s| s.values.iter().flatten())
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let step = tick_step(max);
    let ticks = ((max / step).ceil() as usize).max(1);
    let y_max = step * ticks as f64;
    let y = |v: f64| top + plot_h - plot_h * (v.max(0.0) / y_max).min(1.0);

    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" \
         viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">"
    );
    let _ = writeln!(
        s,
        "<rect x=\"0\" y=\"0\" width=\"{width:.0}\" height=\"{height:.0}\" fill=\"white\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"24\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">{}</text>",
        width / 2.0,
        esc(title)
    );
    // Legend: one row of swatches under the title.
    let mut lx = left;
    for (k, ser) in series.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let _ = writeln!(
            s,
            "<rect x=\"{lx:.1}\" y=\"42\" width=\"12\" height=\"12\" fill=\"{colour}\"/>\
             <text x=\"{:.1}\" y=\"52\">{}</text>",
            lx + 16.0,
            esc(&ser.name)
        );
        lx += 16.0 + 7.0 * ser.name.chars().count() as f64 + 18.0;
    }
    if series
        .iter()
        .any(|ser| ser.values.iter().any(|v| v.is_none()))
    {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"52\" text-anchor=\"end\" fill=\"#555555\">no bar = undefined</text>",
            left + plot_w
        );
    }
    // Grid and y ticks.
    for t in 0..=ticks {
        let v = step * t as f64;
        let yy = y(v);
        let _ = writeln!(
            s,
            "<line x1=\"{left:.1}\" y1=\"{yy:.1}\" x2=\"{:.1}\" y2=\"{yy:.1}\" stroke=\"#dddddd\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            left + plot_w,
            left - 6.0,
            yy + 4.0,
            trim_number(v)
        );
    }
    let _ = writeln!(
        s,
        "<text transform=\"translate(18 {:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
        top + plot_h / 2.0,
        esc(y_label)
    );
    // Bars.
    let n = series.len().max(1) as f64;
    let bar_w = group_w * 0.8 / n;
    for (c, cat) in categories.iter().enumerate() {
        let gx = left + group_w * c as f64;
        if cat == "ALL" && c > 0 {
            let _ = writeln!(
                s,
                "<line x1=\"{gx:.1}\" y1=\"{top:.1}\" x2=\"{gx:.1}\" y2=\"{:.1}\" stroke=\"#444444\" stroke-dasharray=\"4 3\"/>",
                top + plot_h
            );
        }
        for (k, ser) in series.iter().enumerate() {
            let Some(v) = ser.values[c] else { continue };
            let v = if v.is_finite() { v } else { 0.0 };
            let x = gx + group_w * 0.1 + bar_w * k as f64;
            let yy = y(v);
            let _ = writeln!(
                s,
                "<rect class=\"bar\" x=\"{x:.1}\" y=\"{yy:.1}\" width=\"{bar_w:.1}\" height=\"{:.1}\" fill=\"{}\"><title>{} {}: {v:.3}</title></rect>",
                top + plot_h - yy,
                PALETTE[k % PALETTE.len()],
                esc(&ser.name),
                esc(cat)
            );
        }
        let lx = gx + group_w / 2.0;
        let ly = top + plot_h + 14.0;
        let _ = writeln!(
            s,
            "<text transform=\"translate({lx:.1} {ly:.1}) rotate(-40)\" text-anchor=\"end\"{}>{}</text>",
            if cat == "ALL" { " font-weight=\"bold\"" } else { "" },
            esc(cat)
        );
    }
    // Axes.
    let _ = writeln!(
        s,
        "<line x1=\"{left:.1}\" y1=\"{top:.1}\" x2=\"{left:.1}\" y2=\"{:.1}\" stroke=\"black\"/>\
         <line x1=\"{left:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"black\"/>",
        top + plot_h,
        top + plot_h,
        left + plot_w,
        top + plot_h
    );
    s.push_str("</svg>\n");
    s
}

/// One line of a [`line_chart`]: the value at `x = 0, 1, 2, …`.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// Legend label.
    pub name: String,
    /// One value per x position; non-finite values break the line.
    pub values: Vec<f64>,
    /// Drawn dashed (e.g. a reference such as an oracle).
    pub dashed: bool,
}

/// Renders lines over a shared x axis `0 … n − 1` (`n` the longest line) as
/// an SVG document, with the legend in a column to the right.
///
/// The y axis runs from 0 to a multiple of [`tick_step`] at or above the
/// largest finite value, or to `y_max` when given (larger values are drawn
/// at the top edge). Colours follow the bar charts' palette; the ninth line
/// on repeats it, dotted. Deterministic; cost O(total values).
///
/// ```
/// use bfg_eval::charts::{line_chart, Line};
/// let l = vec![Line { name: "ours".into(), values: vec![0.1, 0.2, 0.4], dashed: false }];
/// let svg = line_chart("Ant (iii)", "pair, sorted", "error", &l, None);
/// assert!(svg.starts_with("<svg") && svg.contains("<polyline"));
/// ```
pub fn line_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    lines: &[Line],
    y_max: Option<f64>,
) -> String {
    let (left, top, bottom) = (70.0, 50.0, 60.0);
    let legend_w = 40.0
        + 7.0
            * lines
                .iter()
                .map(|l| l.name.chars().count())
                .max()
                .unwrap_or(0) as f64;
    let (plot_w, plot_h) = (520.0, 320.0);
    let width = left + plot_w + 20.0 + legend_w;
    let height = top + plot_h + bottom;
    let n = lines.iter().map(|l| l.values.len()).max().unwrap_or(0);
    let max = lines
        .iter()
        .flat_map(|l| l.values.iter())
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let top_value = y_max.filter(|m| m.is_finite() && *m > 0.0).unwrap_or(max);
    let step = tick_step(top_value);
    let ticks = ((top_value / step).ceil() as usize).max(1);
    let y_top = step * ticks as f64;
    let y = |v: f64| top + plot_h - plot_h * (v.max(0.0) / y_top).min(1.0);
    let x = |i: usize| {
        if n <= 1 {
            left + plot_w / 2.0
        } else {
            left + plot_w * i as f64 / (n - 1) as f64
        }
    };

    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" \
         viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">"
    );
    let _ = writeln!(
        s,
        "<rect x=\"0\" y=\"0\" width=\"{width:.0}\" height=\"{height:.0}\" fill=\"white\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">{}</text>",
        left + plot_w / 2.0,
        esc(title)
    );
    for t in 0..=ticks {
        let v = step * t as f64;
        let yy = y(v);
        let _ = writeln!(
            s,
            "<line x1=\"{left:.1}\" y1=\"{yy:.1}\" x2=\"{:.1}\" y2=\"{yy:.1}\" stroke=\"#dddddd\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            left + plot_w,
            left - 6.0,
            yy + 4.0,
            trim_number(v)
        );
    }
    // x ticks: 0, n - 1 and up to four between.
    if n > 0 {
        let last = n - 1;
        let mut xs: Vec<usize> = (0..=4).map(|k| last * k / 4).collect();
        xs.dedup();
        for i in xs {
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>",
                x(i),
                top + plot_h + 16.0,
                i + 1
            );
        }
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>",
        left + plot_w / 2.0,
        top + plot_h + 40.0,
        esc(x_label)
    );
    let _ = writeln!(
        s,
        "<text transform=\"translate(18 {:.1}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
        top + plot_h / 2.0,
        esc(y_label)
    );
    for (k, line) in lines.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let dash = if line.dashed {
            " stroke-dasharray=\"6 3\""
        } else if k >= PALETTE.len() {
            " stroke-dasharray=\"2 2\""
        } else {
            ""
        };
        // One polyline per run of finite values.
        let mut runs: Vec<Vec<String>> = vec![Vec::new()];
        for (i, v) in line.values.iter().enumerate() {
            if v.is_finite() {
                runs.last_mut()
                    .expect("never empty")
                    .push(format!("{:.1},{:.1}", x(i), y(*v)));
            } else if !runs.last().expect("never empty").is_empty() {
                runs.push(Vec::new());
            }
        }
        for run in runs.iter().filter(|r| !r.is_empty()) {
            let _ = writeln!(
                s,
                "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\"{dash} points=\"{}\"><title>{}</title></polyline>",
                run.join(" "),
                esc(&line.name)
            );
        }
        let ly = top + 14.0 + 18.0 * k as f64;
        let lx = left + plot_w + 20.0;
        let _ = writeln!(
            s,
            "<line x1=\"{lx:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{colour}\" stroke-width=\"2\"{dash}/>\
             <text x=\"{:.1}\" y=\"{ly:.1}\">{}</text>",
            ly - 4.0,
            lx + 24.0,
            ly - 4.0,
            lx + 30.0,
            esc(&line.name)
        );
    }
    let _ = writeln!(
        s,
        "<line x1=\"{left:.1}\" y1=\"{top:.1}\" x2=\"{left:.1}\" y2=\"{:.1}\" stroke=\"black\"/>\
         <line x1=\"{left:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"black\"/>",
        top + plot_h,
        top + plot_h,
        left + plot_w,
        top + plot_h
    );
    s.push_str("</svg>\n");
    s
}

/// A tick label: up to 3 decimals, trailing zeros removed (`0.25`, `1`).
fn trim_number(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chart_is_deterministic_and_scaled() {
        let cats: Vec<String> = vec!["A".into(), "B<".into(), "ALL".into()];
        let series = vec![
            Series {
                name: "x".into(),
                values: vec![Some(0.5), Some(0.25), Some(0.375)],
            },
            Series {
                name: "y".into(),
                values: vec![None, Some(0.0), Some(1.0)],
            },
        ];
        let a = bar_chart("T", "Y", &cats, &series);
        assert_eq!(a, bar_chart("T", "Y", &cats, &series));
        assert_eq!(a.matches("<rect class=\"bar\"").count(), 5);
        assert!(a.contains("B&lt;"));
        assert!(a.contains("no bar = undefined"));
        assert!(a.contains("stroke-dasharray")); // the ALL separator
                                                 // Max 1.0 -> step 0.2, 5 intervals; the value 1 reaches the top (y = 80).
        assert!(a.contains(">1</text>"));
        assert!(a.contains("y=\"80.0\" width"));
        assert_eq!(trim_number(0.25), "0.25");
        assert_eq!(trim_number(0.0), "0");
    }

    #[test]
    fn line_chart_clips_and_breaks_lines() {
        let lines = vec![
            Line {
                name: "a".into(),
                values: vec![0.0, 0.5, f64::NAN, 3.0],
                dashed: false,
            },
            Line {
                name: "oracle".into(),
                values: vec![0.1, 0.1],
                dashed: true,
            },
        ];
        let svg = line_chart("T", "x", "y", &lines, Some(1.0));
        assert_eq!(svg, line_chart("T", "x", "y", &lines, Some(1.0)));
        // The NaN splits "a" in two; the oracle is one dashed line.
        assert_eq!(svg.matches("<polyline").count(), 3);
        assert!(svg.contains("stroke-dasharray=\"6 3\" points"));
        // y from 0 to 1 (step 0.2): 3.0 is drawn at the top, y = 50.
        assert!(svg.contains("590.0,50.0"), "{svg}");
        assert!(svg.contains(">1</text>"));
        // x positions: 4 values over 520 px.
        assert!(svg.contains("70.0,370.0 243.3,210.0"), "{svg}");
    }
}
