//! ROS `map_server` maps: a YAML file naming an image, with map_server's meanings.
//!
//! Fields: `image` (relative to the YAML's folder), `resolution` (metres a pixel, required),
//! `origin: [x, y, yaw]` (the pose of the lower-left pixel's corner, required), `negate` (0/1
//! or a boolean, default 0), `occupied_thresh` (default 0.65), `free_thresh` (default 0.196),
//! and `mode` (`trinary`, the default, `scale` or `raw`). Other keys are ignored, as map_server
//! ignores them. The thresholds must lie in `[0, 1]` with `free_thresh <= occupied_thresh`.
//!
//! A pixel of brightness `p` (see [`super::image`]) has occupancy `occ = 1 - p` (`p` when
//! `negate`). In `trinary` and `scale` mode it is occupied when `occ > occupied_thresh`, free
//! when `occ < free_thresh`, and unknown otherwise; in `scale` mode the values between are
//! partial occupancy, which a binary world cannot hold, so they follow `--unknown` like unknown
//! cells do (occupied by default, the safe side), and so does a pixel that is not opaque. In
//! `raw` mode the 8-bit sample is the occupancy value itself: 0 to 100 is scaled to `[0, 1]`
//! and compared with the thresholds; any other value (255 is ROS's -1) is unknown.
//!
//! The world is the image's frame in metres, its lower-left corner at `(0, 0)`: the origin's
//! `x, y` become the offset. A yaw other than 0 is kept in the metadata; with
//! [`ImportOptions::apply_yaw`] the world is rotated by it (see [`super::rotate_world`]).

use std::path::{Path, PathBuf};

use serde::Deserialize;
use serde_json::json;

use super::image::{GreyImage, read_grey};
use super::{ImportOptions, Imported, Unknown, map_name, raster_world, rotate_world};
use crate::load_error::{LoadError, read_text};
use crate::world::Metadata;

/// map_server's `mode`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Occupied, free or unknown by the thresholds.
    Trinary,
    /// As trinary, the values between the thresholds being partial occupancy.
    Scale,
    /// The sample is the occupancy value (0 to 100).
    Raw,
}

/// What a cell of the map is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    /// Free space.
    Free,
    /// An obstacle.
    Occupied,
    /// Neither (or partial occupancy in `scale` mode).
    Unknown,
}

/// A parsed and checked map YAML.
#[derive(Debug, Clone, PartialEq)]
pub struct MapYaml {
    /// The image file, resolved against the YAML's folder.
    pub image: PathBuf,
    /// Metres a pixel.
    pub resolution: f64,
    /// `[x, y, yaw]`.
    pub origin: [f64; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Occupancy below which a cell is free.
    pub free_thresh: f64,
    /// How pixel values are read.
    pub mode: Mode,
}

#[derive(Debug, Deserialize)]
struct RawYaml {
    image: Option<String>,
    resolution: Option<f64>,
    origin: Option<Vec<f64>>,
    negate: Option<serde_norway::Value>,
    occupied_thresh: Option<f64>,
    free_thresh: Option<f64>,
    mode: Option<String>,
}

impl MapYaml {
    /// Parses the YAML `text` of the file `path`; errors name the file, the line and the field.
    pub fn parse(text: &str, path: &Path) -> Result<MapYaml, LoadError> {
        let file = path.display().to_string();
        let raw: RawYaml = serde_norway::from_str(text).map_err(|e| {
            let line = e.location().map_or(1, |l| l.line());
            LoadError::parse(&file, line, "yaml", e.to_string())
        })?;
        let err =
            |field: &str, msg: String| LoadError::parse(&file, line_of(text, field), field, msg);
        let missing = |field: &str| err(field, "missing (map_server requires it)".into());
        let image = raw.image.ok_or_else(|| missing("image"))?;
        let resolution = raw.resolution.ok_or_else(|| missing("resolution"))?;
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(err(
                "resolution",
                format!("{resolution} is not a positive number"),
            ));
        }
        let origin = raw.origin.ok_or_else(|| missing("origin"))?;
        let [x, y, yaw] = origin[..] else {
            return Err(err(
                "origin",
                format!("expected [x, y, yaw], got {} numbers", origin.len()),
            ));
        };
        if ![x, y, yaw].iter().all(|v| v.is_finite()) {
            return Err(err("origin", "holds a number that is not finite".into()));
        }
        let negate = match &raw.negate {
            None => false,
            Some(serde_norway::Value::Bool(b)) => *b,
            Some(serde_norway::Value::Number(n)) if n.as_i64() == Some(0) => false,
            Some(serde_norway::Value::Number(n)) if n.as_i64() == Some(1) => true,
            Some(other) => {
                let shown = serde_norway::to_string(other).unwrap_or_default();
                let shown = shown.trim();
                return Err(err("negate", format!("`{shown}` is not 0 or 1")));
            }
        };
        let occupied_thresh = raw.occupied_thresh.unwrap_or(0.65);
        let free_thresh = raw.free_thresh.unwrap_or(0.196);
        for (field, v) in [
            ("occupied_thresh", occupied_thresh),
            ("free_thresh", free_thresh),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(err(field, format!("{v} is not in [0, 1]")));
            }
        }
        if occupied_thresh < free_thresh {
            return Err(err(
                "occupied_thresh",
                format!("{occupied_thresh} is below free_thresh {free_thresh}"),
            ));
        }
        let mode = match raw.mode.as_deref().map(str::trim) {
            None | Some("trinary") => Mode::Trinary,
            Some("scale") => Mode::Scale,
            Some("raw") => Mode::Raw,
            Some(m) => {
                return Err(err("mode", format!("`{m}` is not trinary, scale or raw")));
            }
        };
        let image_path = Path::new(&image);
        let image = if image_path.is_absolute() {
            image_path.to_path_buf()
        } else {
            path.parent().unwrap_or(Path::new("")).join(image_path)
        };
        Ok(MapYaml {
            image,
            resolution,
            origin: [x, y, yaw],
            negate,
            occupied_thresh,
            free_thresh,
            mode,
        })
    }

    /// What a pixel of brightness `p` (and translucency `translucent`) is under this map's
    /// mode, negate and thresholds.
    pub fn classify(&self, p: f32, translucent: bool) -> Cell {
        let p = f64::from(p);
        let occ = match self.mode {
            Mode::Raw => {
                let v = (p * 255.0).round();
                if v > 100.0 {
                    return Cell::Unknown;
                }
                v / 100.0
            }
            _ if self.negate => p,
            _ => 1.0 - p,
        };
        if self.mode == Mode::Scale && translucent {
            Cell::Unknown
        } else if occ > self.occupied_thresh {
            Cell::Occupied
        } else if occ < self.free_thresh {
            Cell::Free
        } else {
            Cell::Unknown
        }
    }

    /// The cells of `img`, row-major, row 0 at the top.
    pub fn cells(&self, img: &GreyImage) -> Vec<Cell> {
        let opaque = img.translucent.is_empty();
        img.brightness
            .iter()
            .enumerate()
            .map(|(k, &p)| self.classify(p, !opaque && img.translucent[k]))
            .collect()
    }
}

/// The 1-based line of the first `field:` key of `text` (1 when it is not there).
fn line_of(text: &str, field: &str) -> usize {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(field)
                .is_some_and(|rest| rest.trim_start().starts_with(':'))
        })
        .map_or(1, |k| k + 1)
}

/// Imports the ROS map whose YAML is `path`.
pub fn import(path: &Path, opts: &ImportOptions) -> Result<Imported, LoadError> {
    let text = read_text(path)?;
    let yaml = MapYaml::parse(&text, path)?;
    if !yaml.image.is_file() {
        let why = match std::fs::metadata(&yaml.image) {
            Err(e) => e.to_string(),
            Ok(_) => "is not a file".into(),
        };
        return Err(LoadError::parse(
            path.display().to_string(),
            line_of(&text, "image"),
            "image",
            format!("cannot read {}: {why}", yaml.image.display()),
        ));
    }
    let img = read_grey(&yaml.image)?;
    let cells = yaml.cells(&img);
    let occupied: Vec<bool> = cells
        .iter()
        .map(|&c| match c {
            Cell::Occupied => true,
            Cell::Free => false,
            Cell::Unknown => opts.unknown == Unknown::Occupied,
        })
        .collect();
    let image_file = yaml.image.display().to_string();
    let world = raster_world(
        &occupied,
        img.width,
        img.height,
        yaml.resolution,
        &image_file,
    )?;
    let [ox, oy, yaw] = yaml.origin;
    let (world, offset) = if opts.apply_yaw && yaw != 0.0 {
        let (rotated, shift) = rotate_world(&world, yaw).map_err(|message| LoadError::Invalid {
            file: path.display().to_string(),
            path: "origin".into(),
            message,
        })?;
        (rotated, [ox + shift[0], oy + shift[1]])
    } else {
        (world, [ox, oy])
    };
    let count = |c: Cell| cells.iter().filter(|&&x| x == c).count();
    let mut metadata = Metadata::new();
    metadata.insert("origin".into(), json!(yaml.origin));
    metadata.insert("yaw".into(), json!(yaw));
    metadata.insert("yaw_applied".into(), json!(opts.apply_yaw && yaw != 0.0));
    metadata.insert("resolution".into(), json!(yaml.resolution));
    metadata.insert("units".into(), json!("m"));
    metadata.insert("unknown".into(), json!(opts.unknown.name()));
    metadata.insert(
        "cells".into(),
        json!({
            "free": count(Cell::Free),
            "occupied": count(Cell::Occupied),
            "unknown": count(Cell::Unknown),
        }),
    );
    Ok(Imported {
        name: map_name(path),
        format: "ros",
        world,
        offset,
        metadata,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<MapYaml, String> {
        MapYaml::parse(text, Path::new("dir/m.yaml")).map_err(|e| e.to_string())
    }

    const GOOD: &str = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n\
                        occupied_thresh: 0.65\nfree_thresh: 0.196\n";

    #[test]
    fn a_good_yaml_resolves_its_image_beside_it() {
        let y = parse(GOOD).unwrap();
        assert_eq!(y.image, Path::new("dir/m.pgm"));
        assert_eq!(y.origin, [-1.0, 2.0, 0.0]);
        assert_eq!(y.mode, Mode::Trinary);
    }

    #[test]
    fn bad_thresholds_name_their_line_and_field() {
        let e = parse(&GOOD.replace("0.65", "1.5")).unwrap_err();
        assert_eq!(e, "dir/m.yaml:5: occupied_thresh: 1.5 is not in [0, 1]");
        let e = parse(&GOOD.replace("0.196", "-0.1")).unwrap_err();
        assert_eq!(e, "dir/m.yaml:6: free_thresh: -0.1 is not in [0, 1]");
        let e = parse(&GOOD.replace("0.65", "0.1")).unwrap_err();
        assert_eq!(
            e,
            "dir/m.yaml:5: occupied_thresh: 0.1 is below free_thresh 0.196"
        );
    }

    #[test]
    fn missing_and_malformed_fields_are_named() {
        let e = parse("resolution: 0.05\norigin: [0, 0, 0]\n").unwrap_err();
        assert!(e.starts_with("dir/m.yaml:1: image: missing"), "{e}");
        let e = parse(&GOOD.replace("[-1.0, 2.0, 0.0]", "[1, 2]")).unwrap_err();
        assert_eq!(
            e,
            "dir/m.yaml:3: origin: expected [x, y, yaw], got 2 numbers"
        );
        let e = parse(&format!("{GOOD}mode: fancy\n")).unwrap_err();
        assert_eq!(
            e,
            "dir/m.yaml:7: mode: `fancy` is not trinary, scale or raw"
        );
        let e = parse("image: [\n").unwrap_err();
        assert!(e.starts_with("dir/m.yaml:"), "{e}");
        for (value, shown) in [("2", "2"), ("\"x\"", "x"), ("[1]", "- 1")] {
            let e = parse(&GOOD.replace("negate: 0", &format!("negate: {value}"))).unwrap_err();
            assert_eq!(e, format!("dir/m.yaml:4: negate: `{shown}` is not 0 or 1"));
        }
        assert!(
            parse(&GOOD.replace("negate: 0", "negate: true"))
                .unwrap()
                .negate
        );
    }

    #[test]
    fn trinary_negate_and_raw_follow_map_server() {
        let y = parse(GOOD).unwrap();
        assert_eq!(y.classify(0.0, false), Cell::Occupied);
        assert_eq!(y.classify(254.0 / 255.0, false), Cell::Free);
        assert_eq!(y.classify(205.0 / 255.0, false), Cell::Unknown);
        let n = MapYaml {
            negate: true,
            ..y.clone()
        };
        assert_eq!(n.classify(1.0, false), Cell::Occupied);
        let r = MapYaml {
            mode: Mode::Raw,
            ..y.clone()
        };
        assert_eq!(r.classify(0.0, false), Cell::Free);
        assert_eq!(r.classify(100.0 / 255.0, false), Cell::Occupied);
        assert_eq!(r.classify(1.0, false), Cell::Unknown);
        let s = MapYaml {
            mode: Mode::Scale,
            ..y
        };
        assert_eq!(s.classify(1.0, true), Cell::Unknown);
        assert_eq!(s.classify(1.0, false), Cell::Free);
    }
}
