//! Runs an FMU's default experiment through railtwin-host and prints the wall time.
//!
//! `cargo run --release -p railtwin-host --example run_fmu -- dist/railtwin.fmu [STEP_S [NAME...]]`
//!
//! Each NAME is a Real variable whose final value is printed as `NAME = value`.

use std::time::Instant;

use railtwin_host::{Fmu, StepResult};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "dist/railtwin.fmu".into());
    let fmu = Fmu::open(&path)?;
    let md = fmu.description().clone();
    let h: f64 = match args.next() {
        Some(s) => s.parse()?,
        None => md.default_step_size_s.unwrap_or(1e-3),
    };
    let (start, stop) = (
        md.default_start_time_s.unwrap_or(0.0),
        md.default_stop_time_s.unwrap_or(1.0),
    );
    let outputs: Vec<u32> = md
        .outputs
        .iter()
        .map(|i| &md.variables[i - 1])
        .filter(|v| v.ty == railtwin_host::VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let t0 = Instant::now();
    let mut inst = fmu.instantiate("run")?;
    inst.setup_experiment(start, Some(stop))?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let n = ((stop - start) / h).round() as usize;
    let mut out = vec![0.0; outputs.len()];
    let mut steps = 0;
    for k in 0..n {
        if inst.do_step(start + k as f64 * h, h)? == StepResult::Discarded {
            break;
        }
        inst.get_real_into(&outputs, &mut out)?;
        steps += 1;
    }
    let names: Vec<String> = args.collect();
    for name in &names {
        println!("{name} = {:?}", inst.get_real_by_name(name)?);
    }
    inst.terminate()?;
    println!(
        "{path}: {steps} communication steps of {h} s to {} s, {} outputs each, in {:.3} s",
        start + steps as f64 * h,
        outputs.len(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}
