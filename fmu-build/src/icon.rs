//! `model.png`: a 64 x 64 icon (rotor between two wheels on a rail), drawn and PNG-encoded
//! here. The encoder writes stored (uncompressed) deflate blocks: a few lines instead of an
//! image crate, for a 16 KiB file.

const SIZE: usize = 64;

type Rgba = [u8; 4];
const CLEAR: Rgba = [0, 0, 0, 0];
const BACKGROUND: Rgba = [30, 58, 95, 255];
const RAIL: Rgba = [150, 150, 150, 255];
const WHEEL: Rgba = [200, 205, 210, 255];
const RIM: Rgba = [90, 95, 100, 255];
const SHAFT: Rgba = [230, 160, 40, 255];

fn pixel(x: f64, y: f64) -> Rgba {
    let inside_rounded_square = {
        let (dx, dy) = ((x - 32.0).abs() - 24.0, (y - 32.0).abs() - 24.0);
        dx.max(0.0).hypot(dy.max(0.0)) <= 7.0
    };
    if !inside_rounded_square {
        return CLEAR;
    }
    let wheel = |cx: f64| (x - cx).hypot(y - 34.0);
    let nearest_wheel = wheel(17.0).min(wheel(47.0));
    if (50.0..=53.0).contains(&y) {
        RAIL
    } else if nearest_wheel <= 3.0 {
        SHAFT
    } else if nearest_wheel <= 11.0 {
        WHEEL
    } else if nearest_wheel <= 14.0 {
        RIM
    } else if (y - 34.0).abs() <= 2.0 || ((x - 32.0).abs() <= 5.0 && (y - 34.0).abs() <= 7.0) {
        SHAFT
    } else {
        BACKGROUND
    }
}

pub fn png() -> Vec<u8> {
    let mut rgba = Vec::with_capacity(SIZE * SIZE * 4);
    for y in 0..SIZE {
        for x in 0..SIZE {
            rgba.extend_from_slice(&pixel(x as f64 + 0.5, y as f64 + 0.5));
        }
    }
    encode(SIZE as u32, SIZE as u32, &rgba)
}

fn crc32(data: &[u8]) -> u32 {
    !data.iter().fold(!0u32, |crc, &b| {
        (0..8).fold(crc ^ u32::from(b), |c, _| {
            if c & 1 == 1 {
                (c >> 1) ^ 0xedb8_8320
            } else {
                c >> 1
            }
        })
    })
}

fn adler32(data: &[u8]) -> u32 {
    let (a, b) = data.iter().fold((1u32, 0u32), |(a, b), &x| {
        let a = (a + u32::from(x)) % 65521;
        (a, (b + a) % 65521)
    });
    (b << 16) | a
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let start = out.len();
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let crc = crc32(&out[start..]);
    out.extend_from_slice(&crc.to_be_bytes());
}

/// An 8-bit RGBA image as PNG.
fn encode(width: u32, height: u32, rgba: &[u8]) -> Vec<u8> {
    let mut raw = Vec::with_capacity(rgba.len() + height as usize);
    for row in rgba.chunks(width as usize * 4) {
        raw.push(0); // filter type None
        raw.extend_from_slice(row);
    }
    let mut zlib = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(0xffff).collect();
    for (i, block) in blocks.iter().enumerate() {
        zlib.push(u8::from(i + 1 == blocks.len())); // BFINAL, BTYPE 00 (stored)
        let len = block.len() as u16;
        zlib.extend_from_slice(&len.to_le_bytes());
        zlib.extend_from_slice(&(!len).to_le_bytes());
        zlib.extend_from_slice(block);
    }
    zlib.extend_from_slice(&adler32(&raw).to_be_bytes());

    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut header = Vec::with_capacity(13);
    header.extend_from_slice(&width.to_be_bytes());
    header.extend_from_slice(&height.to_be_bytes());
    header.extend_from_slice(&[8, 6, 0, 0, 0]); // 8 bit, RGBA, deflate, no filter, no interlace
    chunk(&mut png, b"IHDR", &header);
    chunk(&mut png, b"IDAT", &zlib);
    chunk(&mut png, b"IEND", &[]);
    png
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checksums_match_known_values() {
        assert_eq!(crc32(b"123456789"), 0xcbf4_3926);
        assert_eq!(adler32(b"Wikipedia"), 0x11e6_0398);
    }

    #[test]
    fn icon_is_a_png_of_the_right_size() {
        let png = png();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
        assert_eq!(&png[12..16], b"IHDR");
        assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 64);
        assert!(
            png.ends_with(&[0xae, 0x42, 0x60, 0x82]),
            "IEND's CRC closes the file"
        );
    }
}
