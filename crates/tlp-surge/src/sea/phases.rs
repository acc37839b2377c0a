//! Reading a phases file (`--phases FILE`): K phases in radians for k = 1..K, as a 1-D float64
//! `.npy` (NumPy format 1.0-3.0, little- or big-endian `f8`, C order) or a one-column CSV (one
//! number per line; a first line that is not a number is a header; blank lines are skipped).

use super::SeaError;
use std::path::Path;

/// Reads the phases [rad] from `path` (`.npy` by extension or magic, else CSV).
///
/// # Errors
/// [`SeaError::PhasesFile`] naming the file and what is wrong with it.
pub fn read_phases(path: &Path) -> Result<Vec<f64>, SeaError> {
    let err = |message: String| SeaError::PhasesFile {
        path: path.display().to_string(),
        message,
    };
    let bytes = std::fs::read(path).map_err(|e| err(e.to_string()))?;
    if bytes.starts_with(b"\x93NUMPY") {
        parse_npy(&bytes).map_err(err)
    } else {
        let text = String::from_utf8(bytes).map_err(|_| err("not UTF-8 text nor .npy".into()))?;
        parse_csv(&text).map_err(err)
    }
}

fn parse_npy(b: &[u8]) -> Result<Vec<f64>, String> {
    if b.len() < 10 {
        return Err("truncated .npy header".into());
    }
    let major = b[6];
    let (hlen, start) = match major {
        1 => (u16::from_le_bytes([b[8], b[9]]) as usize, 10),
        2 | 3 => {
            if b.len() < 12 {
                return Err("truncated .npy header".into());
            }
            (u32::from_le_bytes([b[8], b[9], b[10], b[11]]) as usize, 12)
        }
        v => return Err(format!("unsupported .npy format version {v}")),
    };
    let header = b.get(start..start + hlen).ok_or("truncated .npy header")?;
    let header = String::from_utf8_lossy(header).replace(' ', "");
    let big = if header.contains("'descr':'<f8'") || header.contains("'descr':'f8'") {
        false
    } else if header.contains("'descr':'>f8'") {
        true
    } else {
        return Err(format!("dtype must be float64 ('<f8'); header {header}"));
    };
    if header.contains("'fortran_order':True") {
        // a 1-D array is the same in either order; only refuse if not 1-D (checked below)
    }
    let shape = header
        .split("'shape':(")
        .nth(1)
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| format!("no shape in header {header}"))?;
    let dims: Vec<&str> = shape.split(',').filter(|s| !s.is_empty()).collect();
    if dims.len() != 1 {
        return Err(format!("array must be 1-D, shape is ({shape})"));
    }
    let n: usize = dims[0]
        .parse()
        .map_err(|_| format!("bad shape ({shape})"))?;
    let data = &b[start + hlen..];
    if data.len() != 8 * n {
        return Err(format!(
            "shape ({n},) needs {} data bytes, the file has {}",
            8 * n,
            data.len()
        ));
    }
    Ok(data
        .chunks_exact(8)
        .map(|c| {
            let a: [u8; 8] = c.try_into().expect("chunks of 8");
            if big {
                f64::from_be_bytes(a)
            } else {
                f64::from_le_bytes(a)
            }
        })
        .collect())
}

fn parse_csv(text: &str) -> Result<Vec<f64>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let cell = line.trim();
        if cell.is_empty() {
            continue;
        }
        if cell.contains(',') {
            return Err(format!("line {}: one column expected, got `{cell}`", i + 1));
        }
        match cell.parse::<f64>() {
            Ok(v) if v.is_finite() => out.push(v),
            Ok(v) => return Err(format!("line {}: phase {v} is not finite", i + 1)),
            Err(_) if out.is_empty() && i == 0 => {} // header
            Err(_) => return Err(format!("line {}: `{cell}` is not a number", i + 1)),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn npy_and_csv() {
        let mut b = b"\x93NUMPY\x01\x00".to_vec();
        let h = "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }";
        let mut header = h.to_string();
        while (10 + header.len() + 1) % 64 != 0 {
            header.push(' ');
        }
        header.push('\n');
        b.extend_from_slice(&(header.len() as u16).to_le_bytes());
        b.extend_from_slice(header.as_bytes());
        for v in [0.5f64, 1.5, 6.0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        assert_eq!(parse_npy(&b).unwrap(), vec![0.5, 1.5, 6.0]);
        assert!(parse_npy(&b[..b.len() - 1]).is_err());
        assert_eq!(
            parse_csv("phase_rad\n0.5\n\n1.5\n").unwrap(),
            vec![0.5, 1.5]
        );
        assert!(parse_csv("0.5\nx\n").is_err());
        assert!(parse_csv("0.5,1\n").is_err());
    }
}
