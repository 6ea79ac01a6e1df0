//! The report of `granshear reproduce`: sections of figures, tables and text, written once as
//! Markdown (`REPORT.md`) and once as HTML (`index.html`) from the same items. Every path in
//! an item is relative to the report's folder and names a file a step wrote there.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};

/// One chapter of the report.
pub struct Section {
    /// Anchor and short name, e.g. `ch3`.
    pub id: &'static str,
    /// Heading, with the thesis chapter.
    pub title: &'static str,
    /// The docs page that explains the differences (relative to the repository).
    pub doc: &'static str,
    /// What it holds, in order.
    pub items: Vec<Item>,
}

/// One thing in a section.
pub enum Item {
    /// A paragraph of text.
    Text(String),
    /// A figure: its thesis number, caption, image and the CSV files behind it.
    Figure {
        /// The thesis's figure number, e.g. `fig. 3.3`.
        label: String,
        /// What it shows.
        caption: String,
        /// The image (SVG or PNG).
        image: PathBuf,
        /// The data drawn.
        data: Vec<PathBuf>,
    },
    /// A table with its thesis number and caption.
    Table {
        /// The thesis's table, figure or equation number.
        label: String,
        /// What it shows.
        caption: String,
        /// Column headings.
        header: Vec<String>,
        /// Rows of cells.
        rows: Vec<Vec<String>>,
    },
    /// A Markdown file a command wrote (paragraphs and pipe tables), included in the report.
    Markdown {
        /// What it is.
        caption: String,
        /// The file.
        path: PathBuf,
    },
    /// A text file a command wrote, shown as it is.
    Output {
        /// What it is.
        caption: String,
        /// The file.
        path: PathBuf,
    },
}

impl Item {
    /// Every file the item refers to.
    pub fn files(&self) -> Vec<&Path> {
        match self {
            Item::Figure { image, data, .. } => {
                let mut v = vec![image.as_path()];
                v.extend(data.iter().map(PathBuf::as_path));
                v
            }
            Item::Output { path, .. } | Item::Markdown { path, .. } => vec![path.as_path()],
            Item::Text(_) | Item::Table { .. } => Vec::new(),
        }
    }
}

/// Checks that every section has content and every referenced file exists under `root`.
pub fn check(root: &Path, sections: &[Section]) -> Result<()> {
    for s in sections {
        if s.items.is_empty() {
            bail!("report section {} ({}) is empty", s.id, s.title);
        }
        for item in &s.items {
            for f in item.files() {
                if !root.join(f).is_file() {
                    bail!(
                        "report section {}: {} is referenced but was not written",
                        s.id,
                        f.display()
                    );
                }
            }
        }
    }
    Ok(())
}

/// The report as Markdown (`root` is where the files of the items live).
pub fn markdown(
    root: &Path,
    title: &str,
    preface: &str,
    sections: &[Section],
    docs: &str,
) -> String {
    let mut m = format!("# {title}\n\n{preface}\n\n");
    for s in sections {
        let _ = writeln!(m, "- [{}](#{})", s.title, s.id);
    }
    for s in sections {
        let _ = write!(
            m,
            "\n<a id=\"{}\"></a>\n\n## {}\n\nExplained in [{doc}]({docs}/{doc}).\n\n",
            s.id,
            s.title,
            doc = s.doc
        );
        for item in &s.items {
            match item {
                Item::Text(t) => {
                    let _ = writeln!(m, "{t}\n");
                }
                Item::Figure {
                    label,
                    caption,
                    image,
                    data,
                } => {
                    let _ = writeln!(m, "![{label}]({})\n", image.display());
                    let _ = write!(m, "**{label}.** {caption}");
                    for d in data {
                        let _ = write!(m, " [{}]({})", file_name(d), d.display());
                    }
                    m.push_str("\n\n");
                }
                Item::Table {
                    label,
                    caption,
                    header,
                    rows,
                } => {
                    let _ = writeln!(m, "**{label}.** {caption}\n");
                    let _ = writeln!(m, "| {} |", header.join(" | "));
                    let _ = writeln!(m, "|{}", " --- |".repeat(header.len()));
                    for r in rows {
                        let _ = writeln!(m, "| {} |", r.join(" | "));
                    }
                    m.push('\n');
                }
                Item::Output { caption, path } => {
                    m.push_str(&md_file_caption(caption, path));
                    let text = std::fs::read_to_string(root.join(path)).unwrap_or_default();
                    let _ = writeln!(m, "```text\n{}\n```\n", text.trim_end());
                }
                Item::Markdown { caption, path } => {
                    m.push_str(&md_file_caption(caption, path));
                    let text = std::fs::read_to_string(root.join(path)).unwrap_or_default();
                    // the file's own headings sit below the section's
                    for line in text.lines() {
                        if line.starts_with('#') {
                            let _ = writeln!(m, "###{line}");
                        } else {
                            let _ = writeln!(m, "{line}");
                        }
                    }
                    m.push('\n');
                }
            }
        }
    }
    m
}

/// The report as one HTML page (`root` is where the text files of [`Item::Output`] live).
pub fn html(root: &Path, title: &str, preface: &str, sections: &[Section], docs: &str) -> String {
    let mut h =
        String::from("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    let _ = writeln!(h, "<title>{}</title>", esc(title));
    h.push_str(STYLE);
    h.push_str("</head>\n<body>\n");
    let _ = writeln!(h, "<h1>{}</h1>\n<p>{}</p>\n<ul>", esc(title), esc(preface));
    for s in sections {
        let _ = writeln!(h, "<li><a href=\"#{}\">{}</a></li>", s.id, esc(s.title));
    }
    h.push_str("</ul>\n");
    for s in sections {
        let _ = writeln!(
            h,
            "<section id=\"{}\">\n<h2>{}</h2>\n<p>Explained in <a href=\"{}/{}\">{}</a>.</p>",
            s.id,
            esc(s.title),
            esc(docs),
            esc(s.doc),
            esc(s.doc)
        );
        for item in &s.items {
            match item {
                Item::Text(t) => {
                    let _ = writeln!(h, "<p>{}</p>", esc(t));
                }
                Item::Figure {
                    label,
                    caption,
                    image,
                    data,
                } => {
                    let _ = write!(
                        h,
                        "<figure>\n<img src=\"{}\" alt=\"{}\">\n<figcaption><b>{}.</b> {}",
                        esc(&image.to_string_lossy()),
                        esc(label),
                        esc(label),
                        esc(caption)
                    );
                    for d in data {
                        let _ = write!(
                            h,
                            " <a href=\"{}\">{}</a>",
                            esc(&d.to_string_lossy()),
                            esc(&file_name(d))
                        );
                    }
                    h.push_str("</figcaption>\n</figure>\n");
                }
                Item::Table {
                    label,
                    caption,
                    header,
                    rows,
                } => {
                    let _ = writeln!(
                        h,
                        "<table>\n<caption><b>{}.</b> {}</caption>\n<thead><tr>",
                        esc(label),
                        esc(caption)
                    );
                    for c in header {
                        let _ = write!(h, "<th>{}</th>", esc(c));
                    }
                    h.push_str("</tr></thead>\n<tbody>\n");
                    for r in rows {
                        h.push_str("<tr>");
                        for c in r {
                            let _ = write!(h, "<td>{}</td>", esc(c));
                        }
                        h.push_str("</tr>\n");
                    }
                    h.push_str("</tbody>\n</table>\n");
                }
                Item::Markdown { caption, path } => {
                    let text = std::fs::read_to_string(root.join(path)).unwrap_or_default();
                    h.push_str(&html_file_caption(caption, path));
                    h.push_str(&markdown_html(&text));
                }
                Item::Output { caption, path } => {
                    let text = std::fs::read_to_string(root.join(path)).unwrap_or_default();
                    h.push_str(&html_file_caption(caption, path));
                    let _ = writeln!(h, "<pre>{}</pre>", esc(text.trim_end()));
                }
            }
        }
        h.push_str("</section>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

/// The Markdown a command writes (headings, paragraphs, pipe tables, `code`) as HTML.
fn markdown_html(text: &str) -> String {
    let mut h = String::new();
    let mut para = String::new();
    let mut table: Vec<Vec<String>> = Vec::new();
    let flush = |h: &mut String, para: &mut String, table: &mut Vec<Vec<String>>| {
        if !para.is_empty() {
            let _ = writeln!(h, "<p>{}</p>", inline(para.trim()));
            para.clear();
        }
        if !table.is_empty() {
            h.push_str("<table>\n");
            for (i, row) in table.iter().enumerate() {
                let tag = if i == 0 { "th" } else { "td" };
                h.push_str("<tr>");
                for c in row {
                    let _ = write!(h, "<{tag}>{}</{tag}>", inline(c));
                }
                h.push_str("</tr>\n");
            }
            h.push_str("</table>\n");
            table.clear();
        }
    };
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with('|') {
            if !para.is_empty() {
                flush(&mut h, &mut para, &mut Vec::new());
            }
            let cells: Vec<String> = t
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect();
            if !cells
                .iter()
                .all(|c| c.chars().all(|ch| ch == '-' || ch == ':'))
            {
                table.push(cells);
            }
        } else if t.is_empty() {
            flush(&mut h, &mut para, &mut table);
        } else if let Some(head) = t.strip_prefix('#') {
            flush(&mut h, &mut para, &mut table);
            let _ = writeln!(
                h,
                "<h4>{}</h4>",
                inline(head.trim_start_matches('#').trim())
            );
        } else {
            if !table.is_empty() {
                flush(&mut h, &mut String::new(), &mut table);
            }
            para.push_str(t);
            para.push(' ');
        }
    }
    flush(&mut h, &mut para, &mut table);
    h
}

/// Escaped text with `code` spans.
fn inline(s: &str) -> String {
    let mut o = String::new();
    for (i, part) in esc(s).split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(o, "<code>{part}</code>");
        } else {
            o.push_str(part);
        }
    }
    o
}

/// The HTML "caption (link to the file):" above a file's contents.
fn html_file_caption(caption: &str, path: &Path) -> String {
    format!(
        "<p>{} (<a href=\"{}\">{}</a>):</p>\n",
        esc(caption),
        esc(&path.to_string_lossy()),
        esc(&file_name(path))
    )
}

/// "caption ([name](path)):" above a file's contents.
fn md_file_caption(caption: &str, path: &Path) -> String {
    format!("{caption} ([{}]({})):\n\n", file_name(path), path.display())
}

fn file_name(p: &Path) -> String {
    p.file_name().map_or_else(
        || p.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// `s` with the five HTML special characters escaped.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

const STYLE: &str = "<style>\nbody{font-family:sans-serif;max-width:62rem;margin:2rem auto;padding:0 1rem;line-height:1.45}\nfigure{margin:1.5rem 0}img{max-width:100%;border:1px solid #ddd}\ntable{border-collapse:collapse;margin:1rem 0}td,th{border:1px solid #ccc;padding:.2rem .5rem;text-align:left;vertical-align:top}\ncaption{text-align:left;padding:.3rem 0}pre{background:#f6f6f6;padding:.5rem;overflow-x:auto;font-size:.85rem}\n</style>\n";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn html_escapes_the_five_special_characters() {
        assert_eq!(
            esc("a<b & \"c\" > 'd'"),
            "a&lt;b &amp; &quot;c&quot; &gt; &#39;d&#39;"
        );
    }

    #[test]
    fn a_missing_file_or_an_empty_section_fails_the_check() {
        let dir = std::env::temp_dir().join(format!("gs-report-check-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fig = |image: &str| Section {
            id: "x",
            title: "X",
            doc: "docs/x.md",
            items: vec![Item::Figure {
                label: "fig. 1".into(),
                caption: String::new(),
                image: image.into(),
                data: vec![],
            }],
        };
        std::fs::write(dir.join("a.svg"), "<svg/>").unwrap();
        assert!(check(&dir, &[fig("a.svg")]).is_ok());
        assert!(check(&dir, &[fig("b.svg")]).is_err());
        let empty = Section {
            id: "y",
            title: "Y",
            doc: "docs/y.md",
            items: vec![],
        };
        assert!(check(&dir, &[empty]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
