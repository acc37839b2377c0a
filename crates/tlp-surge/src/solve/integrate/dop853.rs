//! DOP853: the explicit Runge-Kutta method of order 8 of Dormand & Prince with error estimators
//! of orders 5 and 3 and a continuous extension of order 7.
//!
//! Hairer, Norsett & Wanner, Solving Ordinary Differential Equations I, 2nd ed. (1993): the
//! method in II.5 (Table 5.4 discussion, "DOP853"), the error estimate combining the 5th- and
//! 3rd-order embedded solutions and the step-size controller in II.4 and II.10, the dense output
//! in II.6 and II.10. The coefficient tables below are the published ones, written as a full
//! lower-triangular tableau; the unit tests check them against the order conditions (row sums,
//! quadrature and several non-bushy trees up to order 8) and measure the orders of the step and
//! of the dense output.
//!
//! Stages 1..=12 make the step (11 evaluations: stage 1 is the previous step's last); stage 13
//! is f(t + h, y1) (first stage of the next step, FSAL), evaluated only once the step has been
//! accepted, as `dop853.f` does; stages 14..=16 are used only by the dense output and are computed lazily, once per accepted
//! step that contains an interior output time.

// The tables keep the published 30 digits so they can be compared with the source by eye.
#![allow(clippy::excessive_precision)]

use super::driver::{Stepper, Trial};
use crate::eom::EquationOfMotion;
use crate::solve::Sample;

/// Number of stages including the three of the dense output.
const S: usize = 16;

/// Nodes c_i (index 0 is stage 1).
pub(super) const C: [f64; S] = [
    0.0,
    0.526_001_519_587_677_318_785_587_544_488e-1,
    0.789_002_279_381_515_978_178_381_316_732e-1,
    0.118_350_341_907_227_396_726_757_197_510,
    0.281_649_658_092_772_603_273_242_802_490,
    1.0 / 3.0,
    0.25,
    4.0 / 13.0,
    127.0 / 195.0,
    0.6,
    6.0 / 7.0,
    1.0,
    1.0,
    0.1,
    0.2,
    7.0 / 9.0,
];

/// Weights of the 8th-order solution over stages 1..=12 (also row 13 of the tableau).
pub(super) const B: [f64; 12] = [
    5.429_373_411_656_876_223_805_357_663_63e-2,
    0.0,
    0.0,
    0.0,
    0.0,
    4.450_312_892_752_408_881_441_139_505_66,
    1.891_517_899_314_500_383_042_815_990_44,
    -5.801_203_960_010_584_781_467_211_422_7,
    3.111_643_669_578_198_944_089_160_623_7e-1,
    -1.521_609_496_625_160_785_561_788_068_05e-1,
    2.013_654_008_040_303_483_747_765_375_01e-1,
    4.471_061_572_777_259_051_768_855_690_43e-2,
];

/// Coefficients of the 5th-order error estimate, sum er_i k_i (stages 1..=12).
pub(super) const ER: [f64; 12] = [
    0.131_200_449_941_948_807_325_010_299_6e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.122_515_644_637_620_444_072_056_975_3e1,
    -0.495_758_949_657_250_191_521_407_995_2,
    0.166_437_718_245_498_653_696_153_041_5e1,
    -0.350_328_848_749_973_681_688_648_729_0,
    0.334_179_118_713_017_479_029_731_884_1,
    0.819_232_064_851_157_124_657_074_261_3e-1,
    -0.223_553_078_638_862_952_588_442_784_5e-1,
];

/// Weights of the 3rd-order embedded solution: stages 1, 9 and 12.
pub(super) const BHH: [f64; 3] = [
    0.244_094_488_188_976_377_952_755_905_512,
    0.733_846_688_281_611_857_341_361_741_547,
    0.220_588_235_294_117_647_058_823_529_412e-1,
];

/// The tableau a_ij, row i = stage i + 1 (zero-padded). Row 12 (stage 13) is the weights `B`.
pub(super) const A: [[f64; S]; S] = {
    let mut a = [[0.0; S]; S];
    a[1][0] = 5.260_015_195_876_773_187_855_875_444_88e-2;

    a[2][0] = 1.972_505_698_453_789_945_445_953_291_83e-2;
    a[2][1] = 5.917_517_095_361_369_836_337_859_875_49e-2;

    a[3][0] = 2.958_758_547_680_684_918_168_929_937_75e-2;
    a[3][2] = 8.876_275_643_042_054_754_506_789_813_24e-2;

    a[4][0] = 2.413_651_341_592_666_855_023_697_986_65e-1;
    a[4][2] = -8.845_494_793_282_860_853_448_649_627_17e-1;
    a[4][3] = 9.248_340_032_617_920_031_157_379_665_43e-1;

    a[5][0] = 3.703_703_703_703_703_703_703_703_703_7e-2;
    a[5][3] = 1.708_286_087_294_738_712_796_044_821_73e-1;
    a[5][4] = 1.254_676_875_668_224_250_166_918_141_23e-1;

    a[6][0] = 3.710_937_5e-2;
    a[6][3] = 1.702_522_110_195_440_393_149_780_602_72e-1;
    a[6][4] = 6.021_653_898_045_596_068_502_193_972_83e-2;
    a[6][5] = -1.757_812_5e-2;

    a[7][0] = 3.709_200_011_850_479_271_087_793_198_36e-2;
    a[7][3] = 1.703_839_257_122_399_938_102_140_547_05e-1;
    a[7][4] = 1.072_620_304_463_732_846_518_091_991_68e-1;
    a[7][5] = -1.531_943_774_862_440_175_279_361_582_36e-2;
    a[7][6] = 8.273_789_163_814_022_887_584_737_660_02e-3;

    a[8][0] = 6.241_109_587_160_757_171_144_295_778_12e-1;
    a[8][3] = -3.360_892_629_446_941_294_068_571_098_25;
    a[8][4] = -8.682_193_468_417_260_068_181_898_914_53e-1;
    a[8][5] = 2.759_209_969_944_670_830_494_156_007_97e1;
    a[8][6] = 2.015_406_755_047_789_340_861_867_889_79e1;
    a[8][7] = -4.348_988_418_106_995_884_773_662_551_44e1;

    a[9][0] = 4.776_625_364_382_643_658_904_339_085_27e-1;
    a[9][3] = -2.488_114_619_971_667_641_926_425_864_68;
    a[9][4] = -5.902_908_268_368_429_963_714_464_757_43e-1;
    a[9][5] = 2.123_005_144_818_119_423_472_889_498_97e1;
    a[9][6] = 1.527_923_363_288_242_358_325_969_229_38e1;
    a[9][7] = -3.328_821_096_898_486_291_944_532_655_87e1;
    a[9][8] = -2.033_120_170_850_862_613_582_229_285_93e-2;

    a[10][0] = -9.371_424_300_859_873_257_170_402_165_8e-1;
    a[10][3] = 5.186_372_428_844_063_708_300_238_532_09;
    a[10][4] = 1.091_437_348_996_729_578_185_002_546_54;
    a[10][5] = -8.149_787_010_746_926_125_139_972_673_57;
    a[10][6] = -1.852_006_565_999_695_986_415_661_807_01e1;
    a[10][7] = 2.273_948_709_935_050_428_189_700_567_34e1;
    a[10][8] = 2.493_605_552_679_652_389_870_893_967_62;
    a[10][9] = -3.046_764_471_898_219_500_382_366_902_2;

    a[11][0] = 2.273_310_147_516_538_207_923_597_684_49;
    a[11][3] = -1.053_449_546_673_725_019_840_666_898_79e1;
    a[11][4] = -2.000_872_058_224_862_499_096_757_184_44;
    a[11][5] = -1.795_893_186_311_879_891_727_659_505_34e1;
    a[11][6] = 2.794_888_452_941_996_005_084_998_088_37e1;
    a[11][7] = -2.858_998_277_135_023_694_740_655_086_74;
    a[11][8] = -8.872_856_933_530_629_544_335_492_892_58;
    a[11][9] = 1.236_056_717_579_430_306_472_662_015_28e1;
    a[11][10] = 6.433_927_460_157_635_303_559_704_840_46e-1;

    let mut j = 0;
    while j < 12 {
        a[12][j] = B[j];
        j += 1;
    }

    a[13][0] = 5.616_750_228_304_795_233_929_092_196_81e-2;
    a[13][6] = 2.535_002_102_166_248_110_887_947_653_33e-1;
    a[13][7] = -2.462_390_374_708_024_899_174_414_754_41e-1;
    a[13][8] = -1.241_914_232_638_163_604_690_101_406_26e-1;
    a[13][9] = 1.532_917_982_787_656_973_120_632_268_5e-1;
    a[13][10] = 8.201_052_295_634_689_884_916_666_020_57e-3;
    a[13][11] = 7.567_897_660_545_699_761_386_035_895_84e-3;
    a[13][12] = -8.298e-3;

    a[14][0] = 3.183_464_816_350_214_050_607_684_732_61e-2;
    a[14][5] = 2.830_090_967_236_677_552_883_229_614_02e-2;
    a[14][6] = 5.354_198_830_743_856_762_237_973_843_72e-2;
    a[14][7] = -5.492_374_857_139_098_846_465_693_403_06e-2;
    a[14][10] = -1.083_473_286_972_493_228_585_093_169_94e-4;
    a[14][11] = 3.825_710_908_356_584_129_549_201_923_23e-4;
    a[14][12] = -3.404_650_086_874_045_608_029_771_144_92e-4;
    a[14][13] = 1.413_124_436_746_325_002_780_746_183_66e-1;

    a[15][0] = -4.288_963_015_837_919_234_085_735_386_92e-1;
    a[15][5] = -4.697_621_415_361_163_843_144_494_472_06;
    a[15][6] = 7.683_421_196_062_599_041_842_409_538_78;
    a[15][7] = 4.068_989_818_397_110_079_702_135_543_31;
    a[15][8] = 3.567_271_874_552_811_092_706_695_430_21e-1;
    a[15][12] = -1.399_024_165_159_014_621_294_180_097_34e-3;
    a[15][13] = 2.947_514_789_152_772_338_955_627_214_9;
    a[15][14] = -9.150_958_472_179_870_010_818_701_871_38;
    a
};

/// Dense-output coefficients d_{4..7, j}: rcont_{5+r} = h sum_j D[r][j] k_j (stages 1..=16).
pub(super) const D: [[f64; S]; 4] = {
    let mut d = [[0.0; S]; 4];
    let rows: [[f64; 12]; 4] = [
        [
            -0.842_893_827_610_901_286_513_534_911_42e1,
            0.566_714_953_519_377_769_625_317_835_90,
            -0.306_894_994_594_989_169_127_973_047_27e1,
            0.238_466_765_651_206_982_877_281_496_80e1,
            0.211_703_458_244_502_827_671_551_499_46e1,
            -0.871_391_583_777_972_992_067_899_074_90,
            0.224_043_743_026_078_827_585_417_716_50e1,
            0.631_578_778_769_468_818_155_702_492_90,
            -0.889_903_364_513_333_108_206_981_174_00e-1,
            0.181_485_055_208_547_272_566_564_049_62e2,
            -0.919_463_239_247_835_540_004_519_844_36e1,
            -0.443_603_638_759_489_396_643_105_720_00e1,
        ],
        [
            0.104_275_086_425_791_346_034_131_510_09e2,
            0.242_283_491_775_258_182_884_301_753_19e3,
            0.165_200_451_717_270_281_985_053_948_87e3,
            -0.374_546_754_722_690_202_795_183_121_52e3,
            -0.221_136_668_531_253_060_362_709_385_78e2,
            0.773_343_266_847_226_383_896_038_988_08e1,
            -0.306_740_847_310_893_981_820_612_136_26e2,
            -0.933_213_052_643_022_787_295_672_217_06e1,
            0.156_972_381_217_708_438_861_310_910_75e2,
            -0.311_394_032_195_651_776_772_828_504_11e2,
            -0.935_292_435_884_447_838_657_138_626_64e1,
            0.358_168_414_863_940_837_524_658_985_40e2,
        ],
        [
            0.199_850_532_420_024_338_209_876_536_17e2,
            -0.387_037_308_749_351_765_551_059_017_42e3,
            -0.189_178_138_195_167_568_828_308_383_28e3,
            0.527_808_159_205_423_649_005_610_166_86e3,
            -0.115_739_025_399_596_301_261_418_711_34e2,
            0.688_123_269_469_630_001_696_669_226_61e1,
            -0.100_060_509_669_108_384_031_838_609_80e1,
            0.777_713_779_805_344_320_928_692_657_40,
            -0.277_820_575_235_350_840_659_320_043_39e1,
            -0.601_966_952_312_641_207_582_673_808_46e2,
            0.843_204_055_066_771_610_181_599_037_84e2,
            0.119_922_911_361_827_893_280_351_300_30e2,
        ],
        [
            -0.256_939_334_627_037_490_033_125_861_29e2,
            -0.154_189_748_690_236_433_740_539_936_27e3,
            -0.231_529_379_176_045_495_675_360_391_09e3,
            0.357_639_117_910_614_123_782_853_499_10e3,
            0.934_053_241_836_243_100_039_076_917_04e2,
            -0.374_583_231_364_516_331_568_751_393_51e2,
            0.104_099_649_508_962_300_451_472_461_84e3,
            0.298_402_934_266_605_031_233_443_635_79e2,
            -0.435_334_565_900_111_437_544_321_750_58e2,
            0.963_245_539_591_882_829_483_949_506_00e2,
            -0.391_772_616_756_154_391_652_314_861_72e2,
            -0.149_726_836_257_985_625_814_221_252_76e3,
        ],
    ];
    // Stages carrying dense coefficients: 1, 6..=16 (0-based 0, 5..=15).
    let cols: [usize; 12] = [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15];
    let mut r = 0;
    while r < 4 {
        let mut c = 0;
        while c < 12 {
            d[r][cols[c]] = rows[r][c];
            c += 1;
        }
        r += 1;
    }
    d
};

/// DOP853 stepper: the stage derivatives of the last attempted step (k = f(t, y) for
/// y = (x, v): `kx` = v-stage values, `kv` = accelerations) and the dense-output state.
#[derive(Debug, Clone)]
pub(super) struct Dop853 {
    kx: [f64; S],
    kv: [f64; S],
    /// Dense coefficients (rcont1..8 of Hairer's code) for x and v, valid when `dense_ready`.
    rx: [f64; 8],
    rv: [f64; 8],
    dense_ready: bool,
}

impl Default for Dop853 {
    fn default() -> Self {
        Self {
            kx: [0.0; S],
            kv: [0.0; S],
            rx: [0.0; 8],
            rv: [0.0; 8],
            dense_ready: false,
        }
    }
}

impl Dop853 {
    /// Evaluates stage `i` (0-based) from the stages before it.
    ///
    /// Skips the structural zeros of the tableau: a_i2 = 0 for i >= 4 and a_i3 = 0 for i >= 6
    /// (1-based), so rows 4..=5 sum over stages 1, 3.. and rows 6.. over stages 1, 4... The
    /// skipped terms are exact zeros, so the sums (and the step counts) are unchanged bit for bit.
    #[inline]
    fn stage<E: EquationOfMotion + ?Sized>(&mut self, eom: &E, y0: &Sample, h: f64, i: usize) {
        let row = &A[i];
        let first = match i {
            0..=2 => 1,
            3 | 4 => 2,
            _ => 3,
        };
        let mut sx = row[0] * self.kx[0];
        let mut sv = row[0] * self.kv[0];
        for ((a, kx), kv) in row[first..i]
            .iter()
            .zip(&self.kx[first..i])
            .zip(&self.kv[first..i])
        {
            sx += a * kx;
            sv += a * kv;
        }
        let x = y0.x + h * sx;
        let v = y0.v + h * sv;
        self.kx[i] = v;
        self.kv[i] = eom.acceleration(y0.t + C[i] * h, x, v);
    }

    /// Stages 14..=16 and the dense coefficients of the accepted step from `y0` to `y1`.
    fn prepare_dense<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: &Sample,
        y1: &Sample,
        h: f64,
    ) {
        // Stage 13 is f(t1, y1), already known from the step.
        self.kx[12] = y1.v;
        self.kv[12] = y1.a;
        for i in 13..S {
            self.stage(eom, y0, h, i);
        }
        let fill = |r: &mut [f64; 8], y0: f64, y1: f64, k: &[f64; S]| {
            let ydiff = y1 - y0;
            let bspl = h * k[0] - ydiff;
            r[0] = y0;
            r[1] = ydiff;
            r[2] = bspl;
            r[3] = ydiff - h * k[12] - bspl;
            for (m, row) in D.iter().enumerate() {
                r[4 + m] = h * row.iter().zip(k.iter()).map(|(d, k)| d * k).sum::<f64>();
            }
        };
        fill(&mut self.rx, y0.x, y1.x, &self.kx);
        fill(&mut self.rv, y0.v, y1.v, &self.kv);
        self.dense_ready = true;
    }
}

/// The 7th-order polynomial of Hairer's CONTD8 at `s` in [0, 1].
#[inline]
fn contd8(r: &[f64; 8], s: f64) -> f64 {
    let s1 = 1.0 - s;
    let conpar = r[4] + s * (r[5] + s1 * (r[6] + s * r[7]));
    r[0] + s * (r[1] + s1 * (r[2] + s * (r[3] + s1 * conpar)))
}

impl Stepper for Dop853 {
    const ADAPTIVE: bool = true;
    const ORDER: i32 = 8;

    fn attempt<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: Sample,
        h: f64,
        t1: f64,
        rtol: f64,
        atol: f64,
    ) -> Trial {
        self.dense_ready = false;
        self.kx[0] = y0.v;
        self.kv[0] = y0.a;
        for i in 1..12 {
            self.stage(eom, &y0, h, i);
        }
        // b_j = er_j = 0 for stages 2..=5: sum stage 1 and stages 6..=12.
        let mut bx = B[0] * self.kx[0];
        let mut bv = B[0] * self.kv[0];
        let mut ex = ER[0] * self.kx[0];
        let mut ev = ER[0] * self.kv[0];
        for j in 5..12 {
            bx += B[j] * self.kx[j];
            bv += B[j] * self.kv[j];
            ex += ER[j] * self.kx[j];
            ev += ER[j] * self.kv[j];
        }
        let x = y0.x + h * bx;
        let v = y0.v + h * bv;

        // Error: the 5th-order estimate, damped by the 3rd-order one (Hairer's DOP853).
        let e3x = bx - BHH[0] * self.kx[0] - BHH[1] * self.kx[8] - BHH[2] * self.kx[11];
        let e3v = bv - BHH[0] * self.kv[0] - BHH[1] * self.kv[8] - BHH[2] * self.kv[11];
        let skx = atol + rtol * y0.x.abs().max(x.abs());
        let skv = atol + rtol * y0.v.abs().max(v.abs());
        let err5 = (ex / skx).powi(2) + (ev / skv).powi(2);
        let err3 = (e3x / skx).powi(2) + (e3v / skv).powi(2);
        let mut deno = err5 + 0.01 * err3;
        if deno <= 0.0 {
            deno = 1.0;
        }
        let err = h.abs() * err5 * (1.0 / (2.0 * deno)).sqrt();
        // The end acceleration (stage 13, FSAL) only once the step is accepted.
        Trial {
            end: Sample {
                t: t1,
                x,
                v,
                a: f64::NAN,
            },
            err,
            evals: 11,
        }
    }

    #[inline]
    fn accept<E: EquationOfMotion + ?Sized>(&mut self, eom: &E, end: &mut Sample) -> u64 {
        end.a = eom.acceleration(end.t, end.x, end.v);
        1
    }

    fn dense<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: Sample,
        y1: Sample,
        h: f64,
        theta: f64,
    ) -> (f64, f64, u64) {
        let mut evals = 0;
        if !self.dense_ready {
            self.prepare_dense(eom, &y0, &y1, h);
            evals = 3;
        }
        (contd8(&self.rx, theta), contd8(&self.rv, theta), evals)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dot(w: &[f64], v: &[f64]) -> f64 {
        w.iter().zip(v).map(|(a, b)| a * b).sum()
    }

    /// sum_j a_ij c_j^(q-1) for every stage i.
    fn a_times(v: &[f64; S]) -> [f64; S] {
        let mut out = [0.0; S];
        for i in 0..S {
            out[i] = dot(&A[i], v);
        }
        out
    }

    /// The zeros `stage` and the weight sums skip are structural zeros of the tableau.
    #[test]
    fn skipped_coefficients_are_zero() {
        for (i, row) in A.iter().enumerate().skip(3) {
            assert_eq!(row[1].to_bits(), 0, "a[{i}][1]");
            if i >= 5 {
                assert_eq!(row[2].to_bits(), 0, "a[{i}][2]");
            }
        }
        for j in 1..5 {
            assert_eq!(B[j].to_bits(), 0, "b[{j}]");
            assert_eq!(ER[j].to_bits(), 0, "er[{j}]");
        }
    }

    #[test]
    fn rows_sum_to_nodes() {
        for i in 0..S {
            let s: f64 = A[i].iter().sum();
            assert!(
                (s - C[i]).abs() < 1e-13,
                "row {} sums to {s}, c = {}",
                i + 1,
                C[i]
            );
        }
    }

    #[test]
    fn order_conditions_up_to_8() {
        let b: Vec<f64> = B.to_vec();
        let c12 = &C[..12];
        let cq = |q: i32| -> [f64; S] {
            let mut v = [0.0; S];
            for i in 0..S {
                v[i] = C[i].powi(q);
            }
            v
        };
        // Bushy trees: sum b c^(q-1) = 1/q, q = 1..=8.
        for q in 1..=8 {
            let s: f64 = b.iter().zip(c12).map(|(b, c)| b * c.powi(q - 1)).sum();
            assert!((s - 1.0 / q as f64).abs() < 1e-12, "bushy q = {q}: {s}");
        }
        // Trees b c^p A c^(q-1) = (q-1)! ... closed form 1 / (q (p + q + 1)).
        for q in 1..=6 {
            let ac = a_times(&cq(q - 1));
            for p in 0..=(7 - q - 1) {
                let s: f64 = (0..12).map(|i| B[i] * C[i].powi(p) * ac[i]).sum();
                let expected = 1.0 / (q as f64 * (p + q + 1) as f64);
                assert!(
                    (s - expected).abs() < 1e-11,
                    "tree c^{p} A c^{}: {s} vs {expected}",
                    q - 1
                );
            }
        }
        // Tall tree of order 8: b A A A A A A c = 1/8!.
        let mut v = cq(1);
        for _ in 0..6 {
            v = a_times(&v);
        }
        let s = dot(&B, &v[..12]);
        assert!((s - 1.0 / 40320.0).abs() < 1e-13, "tall tree: {s}");
        // A non-bushy order-8 tree: b A (c^2 A c^3): expected 1 / (8 * 4 * 3... ) computed via
        // the density: tree t = [ [tau^2, [tau^3]] ] has gamma = 8 * 7 * 4 = 224.
        let ac3 = a_times(&cq(3));
        let mut inner = [0.0; S];
        for i in 0..S {
            inner[i] = C[i] * C[i] * ac3[i];
        }
        let outer = a_times(&inner);
        let s = dot(&B, &outer[..12]);
        assert!((s - 1.0 / 224.0).abs() < 1e-12, "tree b A(c^2 A c^3): {s}");
    }

    #[test]
    fn embedded_estimators_have_their_orders() {
        // b - er is of order 5 (sum er c^(q-1) = 0 for q <= 5), not 6.
        for q in 1..=5 {
            let s: f64 = (0..12).map(|i| ER[i] * C[i].powi(q - 1)).sum();
            assert!(s.abs() < 1e-12, "er, q = {q}: {s}");
        }
        // The 3rd-order solution on stages 1, 9, 12.
        let nodes = [C[0], C[8], C[11]];
        for q in 1..=3 {
            let s: f64 = (0..3).map(|i| BHH[i] * nodes[i].powi(q - 1)).sum();
            assert!((s - 1.0 / q as f64).abs() < 1e-12, "bhh, q = {q}: {s}");
        }
    }

    /// x'' = -x from (1, 0): x = cos t.
    struct Harmonic;
    impl EquationOfMotion for Harmonic {
        fn acceleration(&self, _t: f64, x: f64, _v: f64) -> f64 {
            -x
        }
        fn is_velocity_independent(&self) -> bool {
            true
        }
    }

    fn slope(hs: &[f64], errs: &[f64]) -> f64 {
        let n = hs.len() as f64;
        let lx: Vec<f64> = hs.iter().map(|h| h.ln()).collect();
        let ly: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
        let mx = lx.iter().sum::<f64>() / n;
        let my = ly.iter().sum::<f64>() / n;
        let num: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
        let den: f64 = lx.iter().map(|x| (x - mx).powi(2)).sum();
        num / den
    }

    /// One step from the exact state: local error O(h^9) at the end, O(h^8) for the dense
    /// output inside the step (order 7).
    #[test]
    fn local_orders_of_step_and_dense_output() {
        let hs = [0.8, 0.6, 0.45, 0.35];
        let (mut e_end, mut e_mid) = (vec![], vec![]);
        let theta = 0.37;
        for &h in &hs {
            let mut st = Dop853::default();
            let y0 = Sample {
                t: 0.0,
                x: 1.0,
                v: 0.0,
                a: -1.0,
            };
            let mut tr = st.attempt(&Harmonic, y0, h, h, 1e-10, 1e-12);
            assert_eq!(tr.evals, 11);
            assert_eq!(st.accept(&Harmonic, &mut tr.end), 1);
            e_end.push((tr.end.x - h.cos()).abs() + (tr.end.v + h.sin()).abs());
            let (x, v, evals) = st.dense(&Harmonic, y0, tr.end, h, theta);
            assert_eq!(evals, 3);
            let t = theta * h;
            e_mid.push((x - t.cos()).abs() + (v + t.sin()).abs());
        }
        let p_end = slope(&hs, &e_end);
        let p_mid = slope(&hs, &e_mid);
        assert!(
            (p_end - 9.0).abs() < 0.5,
            "local order of the step {p_end} ({e_end:?})"
        );
        assert!(
            (p_mid - 8.0).abs() < 0.5,
            "local order of the dense output {p_mid} ({e_mid:?})"
        );
    }
}
