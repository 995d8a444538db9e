//! Flags made at start-up from a registry of the core (each law parameter, each road
//! parameter): one number flag per name, with the values given by name.

use clap::Args;
use std::marker::PhantomData;

/// Where a family of number flags comes from: its names and each one's help.
pub trait FlagNames {
    /// The names, once each (a flag is the name with `-` for `_`).
    fn names() -> Vec<&'static str>;
    /// The help of the flag of `name`.
    fn help(name: &str) -> String;
}

/// One number flag per name of `N`, with the values given by name.
#[derive(Debug, Clone)]
pub struct NumberFlags<N> {
    pub given: Vec<(&'static str, f64)>,
    names: PhantomData<N>,
}

impl<N> Default for NumberFlags<N> {
    fn default() -> Self {
        NumberFlags {
            given: Vec::new(),
            names: PhantomData,
        }
    }
}

/// A name clap keeps for the process's lifetime (made once per flag, at start-up).
fn kept(name: String) -> &'static str {
    Box::leak(name.into_boxed_str())
}

impl<N: FlagNames> clap::FromArgMatches for NumberFlags<N> {
    fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let mut out = Self::default();
        out.update_from_arg_matches(m)?;
        Ok(out)
    }

    fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
        self.given = N::names()
            .into_iter()
            .filter_map(|name| m.get_one::<f64>(name).map(|v| (name, *v)))
            .collect();
        Ok(())
    }
}

impl<N: FlagNames> Args for NumberFlags<N> {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        N::names().into_iter().fold(cmd, |cmd, name| {
            cmd.arg(
                clap::Arg::new(name)
                    .long(kept(name.replace('_', "-")))
                    .value_name(kept(name.to_uppercase()))
                    .value_parser(clap::value_parser!(f64))
                    .allow_negative_numbers(true)
                    .help(N::help(name)),
            )
        })
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}
