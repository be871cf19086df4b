//! `cspace`: the chapter's readouts for any scene, as JSON on stdout (docs/scene-format.md).
//! Bad input: one line on stderr and exit status 2.
use std::process::ExitCode;

use serde_json::{json, Value};

mod commands;

const HELP: &str = "cspace: the numbers of Chapter 4's widgets, for any scene (JSON on stdout)

usage:
  cspace raster SCENE.json | --preset NAME [--engine fast|per-cell] [--thicken R] [--edge-test on] [--max-cost N|none]
  cspace raster3 [--preset NAME | SCENE.json] --l3 L [--n N] [--slices K]
  cspace star --robot '[[x,y],...]' --obstacle '[[x,y],...]' --theta-deg T | --preset star
  cspace gjk --robot ... --obstacle ... --pose X,Y,THETA_DEG
  cspace contacts --robot ... --obstacle ... --pose X,Y,THETA_DEG | --preset contacts_f7 [--at qa|qb]
  cspace doorway [--radius R] [--crate-at X,Y]
  cspace jacobian --lengths L1,L2 --q-deg A,B [--qdot A,B] [--force FX,FY] | --preset jacobian
  cspace linkage --lengths R1,R2,R3,R4 [--theta2-deg T] [--block X,Y]
  cspace translate SCENE.json | --preset rod [--theta-deg T] [--sweep STEP_DEG] [--max-cost N|none]
  cspace figure --out FILE.svg [--preset NAME] [--widget morph|studio|doorway|lens] [--size PX]
  cspace presets
  cspace --help

SCENE.json may be '-' for standard input. Polygons are convex, counterclockwise; angles in degrees.
Errors go to stderr as one line, with exit status 2.

limits (docs/scene-format.md):
  a scene: JSON of at most 4 MB (a file over 16 MiB is not read); arm: 2 to 16 links (raster: 2; raster3: 3, or 2 and --l3);
  at most 256 obstacles of at most 1,000 vertices; rasters 8 to 1,440 cells a side; raster3 --n 8 to 360;
  translate --sweep 0.1 to 90 degrees; --robot and --obstacle at most 1,000 vertices.
  raster refuses over 2e9 column-edge tests (per-cell: 4e8 cell-edge tests; --certify: 3e9), translate --sweep
  over 1.5e10 decomposition steps, each about 10 s; --max-cost N sets another budget, --max-cost none none.
  Long work reports on stderr once a second after the first; Ctrl-C stops it (ended by SIGINT: status 130 in a shell).";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(v) => {
            // A closed pipe (`cspace raster … | head`) ends the output quietly, not with a panic.
            use std::io::Write;
            let text = serde_json::to_string_pretty(&v).unwrap_or_default();
            let _ = writeln!(std::io::stdout(), "{text}");
            ExitCode::SUCCESS
        }
        Err(e) if e == "help" => {
            println!("{HELP}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("cspace: {}", e.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}

/// Parsed `--flag value` pairs and positional arguments.
pub struct Args {
    pub flags: Vec<(String, String)>,
    pub positional: Vec<String>,
}

impl Args {
    fn parse(args: &[String], known: &[&str]) -> Result<Args, String> {
        let mut flags = Vec::new();
        let mut positional = Vec::new();
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if let Some(name) = a.strip_prefix("--") {
                if !known.contains(&name) {
                    return Err(format!(
                        "unknown option --{name}; this command accepts {}",
                        known
                            .iter()
                            .map(|k| format!("--{k}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ));
                }
                let v = it.next().ok_or_else(|| format!("--{name} needs a value"))?;
                flags.push((name.to_string(), v.clone()));
            } else {
                positional.push(a.clone());
            }
        }
        Ok(Args { flags, positional })
    }
    pub fn get(&self, name: &str) -> Option<&str> {
        self.flags
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }
}

fn run(args: &[String]) -> Result<Value, String> {
    let Some(cmd) = args.first() else {
        return Err("help".into());
    };
    let rest = &args[1..];
    match cmd.as_str() {
        "--help" | "-h" | "help" => Err("help".into()),
        "raster" => commands::raster(&Args::parse(
            rest,
            &["preset", "engine", "thicken", "edge-test", "certify", "refine", "max-cost"],
        )?),
        "raster3" => commands::raster3(&Args::parse(rest, &["preset", "l3", "n", "slices"])?),
        "star" => commands::star(&Args::parse(rest, &["robot", "obstacle", "theta-deg", "preset"])?),
        "gjk" => commands::gjk(&Args::parse(rest, &["robot", "obstacle", "pose", "preset"])?),
        "contacts" => commands::contacts(&Args::parse(rest, &["robot", "obstacle", "pose", "preset", "at"])?),
        "doorway" => commands::doorway(&Args::parse(rest, &["radius", "crate-at", "preset"])?),
        "jacobian" => commands::jacobian(&Args::parse(rest, &["lengths", "q-deg", "qdot", "force", "preset"])?),
        "plan" => commands::plan(&Args::parse(rest, &["preset", "planner", "seed", "samples", "step"])?),
        "linkage" => commands::linkage(&Args::parse(rest, &["lengths", "theta2-deg", "block"])?),
        "translate" => commands::translate(&Args::parse(rest, &["preset", "theta-deg", "sweep", "max-cost"])?),
        "figure" => commands::figure(&Args::parse(rest, &["preset", "widget", "out", "size"])?),
        "presets" => Ok(json!({ "presets": cspace::presets::ALL_PRESETS })),
        other => Err(format!("unknown command `{other}`; commands: raster, raster3, star, gjk, contacts, doorway, jacobian, linkage, plan, translate, figure, presets (see cspace --help)")),
    }
}
