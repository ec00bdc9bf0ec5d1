use quakesway_sim::contact::PairKind;
use quakesway_sim::injury::Severity;
use quakesway_sim::obstacle::ObstacleKind;
use quakesway_sim::operator::OperatorMode;
use quakesway_sim::scenario::FurnitureKind;

/// The colours of a recording, as `0xRRGGBBAA`; the legend names them.
pub(crate) struct Palette;

impl Palette {
    /// A contact arrow by pair kind.
    pub(crate) fn contact(kind: PairKind) -> u32 {
        match kind {
            PairKind::BodyBody => 0xe3_1a_9c_ff,
            PairKind::BodyObstacle => 0x17_be_cf_ff,
            PairKind::BodyFloor => 0x8c_56_4b_ff,
        }
    }

    /// Walls and furniture, half transparent so that the bodies stay visible.
    pub(crate) fn obstacle(kind: ObstacleKind) -> u32 {
        match kind {
            ObstacleKind::Wall => 0x9a_9a_9a_80,
            ObstacleKind::Furniture(f) => match f {
                FurnitureKind::Console => 0x4a_6f_a5_c0,
                FurnitureKind::Desk => 0xa0_7a_50_c0,
                FurnitureKind::Cabinet => 0x5a_5a_5a_c0,
                FurnitureKind::WallPanel => 0x20_20_20_c0,
                FurnitureKind::Table => 0xc8_a8_78_c0,
                FurnitureKind::Other => 0x80_80_60_c0,
            },
        }
    }

    /// The floor.
    pub(crate) const FLOOR: u32 = 0xe8_e4_da_ff;

    /// The floor's outline at rest, in the absolute view.
    pub(crate) const REST_OUTLINE: u32 = 0x60_60_60_ff;

    /// An operator's route, goal and CoP, by index in the scenario.
    pub(crate) fn operator(index: usize) -> u32 {
        const CYCLE: [u32; 8] = [
            0x1f_77_b4_ff,
            0xd6_27_28_ff,
            0x2c_a0_2c_ff,
            0x94_67_bd_ff,
            0xff_7f_0e_ff,
            0x8c_56_4b_ff,
            0x17_be_cf_ff,
            0xbc_bd_22_ff,
        ];
        CYCLE[index % CYCLE.len()]
    }

    /// Operator `index`'s body while `mode`: its own colour, full while it
    /// walks, a little darker while it stands, lighter (towards white) while
    /// it falls, and dark once down, so that who is who and what each is
    /// doing both show.
    pub(crate) fn operator_in(index: usize, mode: OperatorMode) -> u32 {
        let rgba = Self::operator(index);
        let [r, g, b] = [24, 16, 8].map(|shift| f64::from((rgba >> shift) & 0xff));
        let shade = |c: f64| -> u32 {
            let v = match mode {
                OperatorMode::Walking => c,
                OperatorMode::Standing => 0.8 * c,
                OperatorMode::Falling => c + 0.5 * (255.0 - c),
                OperatorMode::Down => 0.45 * c,
            };
            v.round().clamp(0.0, 255.0) as u32
        };
        (shade(r) << 24) | (shade(g) << 16) | (shade(b) << 8) | 0xff
    }

    /// An operator's contact spheres: its own colour, mostly transparent.
    pub(crate) fn contact_spheres(index: usize) -> u32 {
        (Self::operator(index) & 0xffff_ff00) | 0x50
    }

    /// Forward-backward, left-right and vertical series.
    pub(crate) const AXES3: [u32; 3] = [0xd6_27_28_ff, 0x2c_a0_2c_ff, 0x1f_77_b4_ff];

    /// Floor acceleration x, y, z and the composite.
    pub(crate) const FLOOR_SERIES: [u32; 4] = [0xd6_27_28_ff, 0x2c_a0_2c_ff, 0x1f_77_b4_ff, 0xd0_d0_d0_ff];

    /// Legs and trunk in each plane.
    pub(crate) const ANGLES: [u32; 4] = [0xd6_27_28_ff, 0xff_7f_0e_ff, 0x1f_77_b4_ff, 0x17_be_cf_ff];

    /// An injury finding's marker by the operator's severity.
    pub(crate) fn severity(severity: Severity) -> u32 {
        match severity {
            Severity::None => 0x8f_a8_8f_ff,
            Severity::Minor => 0xff_bf_00_ff,
            Severity::Serious => 0xd6_27_28_ff,
        }
    }

    /// The head acceleration series.
    pub(crate) const HEAD_ACCELERATION: u32 = 0x94_67_bd_ff;

    /// The walking threshold line.
    pub(crate) const THRESHOLD: u32 = 0xff_d7_00_ff;
}

/// `0xRRGGBBAA` as a Rerun colour.
pub(crate) fn color(rgba: u32) -> rerun::Color {
    rerun::Color::from_u32(rgba)
}
