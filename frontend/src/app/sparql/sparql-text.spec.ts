import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { appendValues, fillValues, iri, replaceIri, replaceSlot, restrict, restrictRows } from './sparql-text';

const sparql = (p: string) => readFileSync(join(__dirname, '../../../../sparql', p), 'utf8');
const O = 'http://kb.local/rest/kb/bd-thesis-dev.owl#CubeBlock';

describe('VALUES helpers on the real sparql/ files', () => {
  it('restricts every #@restrict ?object line', () => {
    const text = restrict(sparql('annotation/10-planar-faces.ru'), 'object', [O]);
    expect(text).not.toMatch(/^[ \t]*#@restrict/m);
    expect(text.split(`VALUES ?object { <${O}> }`).length - 1).toBe(3); // both sides of the pair join, the single faces
  });
  it('restricts every #@restrict (?object ?gripper) line of plan.ru with rows, not the header comment', () => {
    const G = 'http://kb.local/rest/kb/smerobotics.owl#SchunkWSG50-110Gearbox';
    const text = restrictRows(sparql('planning/plan.ru'), '(?object ?gripper)', [`(<${O}> <${G}>)`]);
    expect(text).not.toMatch(/^[ \t]*#@restrict/m);
    // 13 marker lines in the seven operations (counted in the file: operations 3 and 7 have two each, the poses operation five); the comment naming the marker stays
    expect(text.split(`VALUES (?object ?gripper) { (<${O}> <${G}>) }`).length - 1).toBe(13);
    expect(text).toContain('`#@restrict (?object ?gripper)` line');
    expect(restrictRows('  #@restrict (?a ?b)\n', '(?a ?b)', ['(<x> <y>)', '(<z> <w>)'])).toBe('  VALUES (?a ?b) { (<x> <y>) (<z> <w>) }\n');
    expect(() => restrictRows('SELECT * {}', '(?object ?gripper)', ['(<x> <y>)'])).toThrow();
  });
  it('fills every empty VALUES block of delete.ru and both of no-grasp.ru', () => {
    const del = fillValues(sparql('parts/delete.ru'), '?object', [iri(O)]);
    expect(del).not.toMatch(/VALUES \?object \{\s*\}/);
    expect(del.split(`VALUES ?object { <${O}> }`).length - 1).toBe(13); // operation 0's five branches, the other 7 operations' blocks and the header comment
    const ng = fillValues(sparql('annotation/no-grasp.ru'), '(?face ?noGrasp)', ['(<urn:f> true)']);
    expect(ng.split('VALUES (?face ?noGrasp) { (<urn:f> true) }').length - 1).toBe(2);
  });
  it('names the upload graph in both operations of accept-upload.ru', () => {
    const accept = replaceIri(sparql('parts/accept-upload.ru'), 'urn:upload:the-upload', 'urn:upload:1234');
    expect(accept).not.toContain('urn:upload:the-upload');
    expect(accept.split('<urn:upload:1234>').length - 1).toBe(3); // ADD, DROP and the header comment
    expect(() => replaceIri('DROP ALL', 'urn:upload:the-upload', 'urn:upload:1')).toThrow();
  });
  it('appends a trailing VALUES, replaces $REPLACE$, refuses broken IRIs', () => {
    expect(appendValues('SELECT * {}', '(?a ?b)', ['(<x> <y>)'])).toBe('SELECT * {}\nVALUES (?a ?b) { (<x> <y>) }\n');
    expect(replaceSlot('VALUES (?g ?v) { $REPLACE$ }', ['(<a> <b>)'])).toBe('VALUES (?g ?v) { (<a> <b>) }');
    expect(() => iri('x> } DROP ALL {')).toThrow();
  });
});
